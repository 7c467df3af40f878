#include "lumenBenchOptions.h"

#include "lumenBenchScenes.h"
#include "lumenBuiltinRenderingMethods.h"
#include "lumenError.h"
#include "lumenOptionParsing.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <sstream>

namespace
{
// A comma-separated list without empty or repeated entries.
std::vector<std::string> ParseList(const std::string& option, const std::string& text)
{
  std::vector<std::string> items;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
  {
    if (item.empty())
    {
      throw lumen::Error(option + ": '" + text + "' has an empty entry");
    }
    if (std::find(items.begin(), items.end(), item) != items.end())
    {
      throw lumen::Error(option + ": '" + item + "' is listed twice");
    }
    items.push_back(item);
  }
  if (items.empty() || text.back() == ',')
  {
    throw lumen::Error(option + ": '" + text + "' has an empty entry");
  }
  return items;
}

}

lumen::BenchOptions lumen::ParseBenchOptions(const std::vector<std::string>& args)
{
  BenchOptions o;
  o.DataDirectory = LUMEN_DATA_DIR;
  o.Slices = DefaultBenchSliceCounts();
  bool slicesGiven = false;
  for (size_t i = 0; i < args.size(); ++i)
  {
    const std::string& option = args[i];
    const auto value = [&]() -> const std::string&
    {
      if (i + 1 >= args.size())
      {
        throw lumen::Error(option + ": missing value");
      }
      return args[++i];
    };
    if (option == "--help" || option == "-h")
    {
      o.Help = true;
    }
    else if (option == "--out")
    {
      o.OutputDirectory = value();
      if (o.OutputDirectory.empty())
      {
        throw lumen::Error("--out: empty directory name");
      }
    }
    else if (option == "--scenes")
    {
      o.Scenes = ParseList(option, value());
      for (const auto& scene : o.Scenes)
      {
        const auto& known = BenchSceneNames();
        if (std::find(known.begin(), known.end(), scene) == known.end())
        {
          std::string names;
          for (const auto& name : known)
          {
            names += (names.empty() ? "" : ", ") + name;
          }
          throw lumen::Error("--scenes: unknown scene '" + scene + "' (" + names + ")");
        }
      }
    }
    else if (option == "--mappers")
    {
      o.Mappers = ParseList(option, value());
      for (const auto& mapper : o.Mappers)
      {
        if (!BuiltinRenderingMethods().Find(mapper))
        {
          // Get names the known methods in its message.
          try
          {
            BuiltinRenderingMethods().Get(mapper);
          }
          catch (const lumen::Error& e)
          {
            throw lumen::Error(std::string("--mappers: ") + e.what());
          }
        }
      }
    }
    else if (option == "--size")
    {
      o.Size = ParseSize(option, value(), 16, 4096);
    }
    else if (option == "--frames")
    {
      o.Frames = ParseInteger(option, value(), 1, 1000);
    }
    else if (option == "--rounds")
    {
      o.Rounds = ParseInteger(option, value(), 1, 100);
    }
    else if (option == "--views")
    {
      o.Views = ParseInteger(option, value(), 1, static_cast<int>(scenes::StandardViews().size()));
    }
    else if (option == "--slices")
    {
      o.Slices.clear();
      for (const auto& item : ParseList(option, value()))
      {
        const int count = ParseInteger(option, item, 1, 16384);
        if (std::find(o.Slices.begin(), o.Slices.end(), count) != o.Slices.end())
        {
          throw lumen::Error(option + ": " + std::to_string(count) + " is listed twice");
        }
        o.Slices.push_back(count);
      }
      slicesGiven = true;
    }
    else if (option == "--data-dir")
    {
      o.DataDirectory = value();
    }
    else if (option == "--markdown")
    {
      o.MarkdownFile = value();
      if (o.MarkdownFile.empty())
      {
        throw lumen::Error("--markdown: empty file name");
      }
    }
    else
    {
      throw lumen::Error("unknown option '" + option + "' (see --help)");
    }
  }
  if (slicesGiven &&
    std::none_of(o.Mappers.begin(), o.Mappers.end(),
      [](const std::string& m) { return BuiltinRenderingMethods().Get(m).Capabilities.Slices; }))
  {
    throw lumen::Error("--slices: none of the --mappers takes a slice count (lumen-slice3d does)");
  }
  // "/work/main/../shared/data" reads better in messages and results.md as "/work/shared/data".
  o.DataDirectory = vtksys::SystemTools::CollapseFullPath(o.DataDirectory);
  if (!o.Help && o.OutputDirectory.empty())
  {
    throw lumen::Error("--out DIR is required (see --help)");
  }
  return o;
}

std::string lumen::BenchCommandLine(const std::vector<std::string>& argv)
{
  std::string line;
  for (const auto& arg : argv)
  {
    const bool plain = !arg.empty() &&
      arg.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                            "@%+=:,./_-") == std::string::npos;
    std::string quoted = "'";
    for (char c : arg)
    {
      quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    quoted += "'";
    line += (line.empty() ? "" : " ") + (plain ? arg : quoted);
  }
  return line;
}

std::string lumen::BenchUsage()
{
  std::ostringstream os;
  os << "Usage: lumen-bench --out DIR [options]\n"
        "\n"
        "Measures the speed and accuracy of volume mappers: every scene is rendered by every\n"
        "mapper at every setting with the same preset, camera, image size and sample distance,\n"
        "timed, and compared with a converged reference image.\n"
        "\n"
        "Options:\n"
        "  --out DIR             where the results go (created; required)\n"
        "  --scenes LIST         comma-separated, default phantom,aneurism,aorta,abdomen:\n"
        "                          phantom   lumen::MakePhantom(), preset ct-angio\n"
        "                          aneurism  DATA/aneurism.vti, preset ra-vessels\n"
        "                          aorta     aorta.mha from DATA/vessel-aorta-vmtk.tar.xz\n"
        "                                    (extracted with tar -xJf into DIR/data), preset\n"
        "                                    cta-aorta\n"
        "                          abdomen   the DICOM series in DATA/ct-abdomen-totalseg.tar.xz\n"
        "                                    (extracted likewise, loaded with Lumen's DICOM\n"
        "                                    loader), preset ct-soft-tissue\n"
        "                        a scene whose data is missing is skipped with a message\n"
        "  --mappers LIST        rendering-method registry names, default\n"
        "                        lumen-raycast,vtk-fixed,vtk-gpu; the texture slicers\n"
        "                        lumen-slice3d and lumen-slice2d are not in the default\n"
        "                        (minutes per scene on llvmpipe)\n"
        "  --slices LIST         slice counts for lumen-slice3d, each 1..16384; default\n"
        "                        32,64,128,256,512,1024 (needs a method that takes one)\n"
        "  --size WxH            image size, 16..4096 each; default 512x512\n"
        "  --frames N            timed renders per view, setting and round, 1..1000;\n"
        "                        default 5\n"
        "  --rounds N            timing rounds per scene, 1..100; default 2 (see Timing)\n"
        "  --views N             how many of anterior, lateral, axial; default 3\n"
        "  --data-dir PATH       DATA, the third-party data folder; default\n"
        "                        "
     << vtksys::SystemTools::CollapseFullPath(LUMEN_DATA_DIR)
     << "\n"
        "  --markdown FILE       also write results.md to FILE (its folder must exist), e.g.\n"
        "                        docs/benchmark-results.md; the plots stay in DIR\n"
        "  --help                this text\n"
        "\n"
        "Views (each with zoom 1.3 after VTK's ResetCamera):\n"
        "  anterior  elevation -90\n"
        "  lateral   elevation -90, then azimuth 90 about the new view-up\n"
        "  axial     VTK's default camera, looking down -z\n"
        "\n"
        "Settings: each mapper with a sample distance renders at 4, 2, 1, 1/2 (the default\n"
        "of lumen-render) and 1/4 of the volume's smallest voxel spacing, labelled spacing*4,\n"
        "spacing*2, spacing/1, spacing/2 and spacing/4; lumen-raycast also at 16, 12, 10, 8,\n"
        "7, 6, 5 and 3 times it (spacing*16 ... spacing*3): its error per step is lower, and the\n"
        "speed-up at equal or lower error takes its fastest setting of any step; and the\n"
        "seven powers of two from 16 to 1/4 again with pre-integration (spacing*16+preint\n"
        "...), n/a where the preset has gradient opacity.\n"
        "Everything else comes from the preset. A volume with a direction matrix is rendered\n"
        "with the identity instead (same origin and spacing), since vtk-fixed ignores it in\n"
        "VTK 9.1 and the mappers must see the same scene.\n"
        "\n"
        "Texture slicing: lumen-slice3d (view-aligned slices) renders at each --slices count\n"
        "instead (slices=N, N slices across the volume's depth), then with pre-integration\n"
        "(slices=N+preint). lumen-slice2d (object-aligned stacks: its slices are the voxel\n"
        "planes) renders once (voxel-planes), with pre-integration (voxel-planes+preint) and\n"
        "without opacity correction (voxel-planes+no-opacity-correction). Each is its own\n"
        "series in the plots. Pre-integration refuses gradient opacity, so on a scene whose\n"
        "preset has it (phantom: ct-angio) the +preint rows are n/a, and the slicers also\n"
        "render a variant scene SCENE-no-gradient-opacity: the same volume and preset without\n"
        "gradient_opacity, with its own reference (and lumen-raycast when listed), so that\n"
        "the error is always against a reference of the same transfer function. The\n"
        "sample_distance_mm of a slicer row is empty for slices=N (the distance follows the\n"
        "view's depth) and the plane spacing of the drawn stack for voxel-planes;\n"
        "slices_drawn is the mapper's count of planes that cut the volume.\n"
        "\n"
        "Labels: on the phantom, each of Lumen's mappers in the list also renders its\n"
        "ground-truth label map, at spacing/2 (lumen-slice2d: its voxel planes) with the same\n"
        "camera and preset: without labels, with every label given the preset's own function\n"
        "(the same image: the cost of the label lookup alone) and with\n"
        "resources/segments/phantom-vessels.json, the three interleaved per view; results.md\n"
        "gets their median times and the largest change of the same-image render against the\n"
        "one without labels.\n"
        "\n"
        "Interaction: lumen-raycast, vtk-fixed and vtk-gpu, when listed, render each view at\n"
        "spacing/2 with the main window's settings (the mapper may coarsen while the camera\n"
        "moves) with the window's DesiredUpdateRate at 15 (what the interactor sets while the\n"
        "camera moves) and then at 0.0001 (after it stops); results.md gets both median\n"
        "times and errors.\n"
        "\n"
        "Timing: an offscreen window of fixed size without multisampling; per view and setting\n"
        "one untimed warm-up render, then N renders of the same view, each timed with\n"
        "std::chrono around Render() and WaitForCompletion(). A scene's mappers and settings\n"
        "are timed in --rounds rounds, each with a new scene and window per setting, every\n"
        "other round in reverse order (mapper A's settings, then B's; then B's reversed, then\n"
        "A's): a steady drift of the machine's speed over the minutes a scene takes then\n"
        "shifts every setting alike. median_ms is the median of the frames of all rounds;\n"
        "the images and errors are the first round's.\n"
        "\n"
        "Reference: lumen-raycast in double precision, early ray termination off (opacity 1.0),\n"
        "sample distance = smallest spacing / 16, rendered once per view through the same window\n"
        "path. Its convergence is checked by rendering again at spacing / 32; the change\n"
        "between the two (RMSE, max) is reported as the reference's own error floor.\n"
        "\n"
        "Error: the 8-bit RGB image read back from the window against the reference's, in [0,1]:\n"
        "rmse, max_abs (largest channel difference), psnr_db (10 log10(1/MSE); inf when\n"
        "identical) and ssim (Wang et al., 11x11 Gaussian window, sigma 1.5, mean over RGB).\n"
        "\n"
        "Output in DIR:\n"
        "  results.csv           scene,view,mapper,setting,sample_distance_mm,median_ms,rmse,\n"
        "                        max_abs,psnr_db,ssim,slices_drawn: one row per scene, view,\n"
        "                        mapper, setting (slices_drawn empty for non-slicers)\n"
        "  reference.csv         the reference per scene and view: its step, render time and\n"
        "                        its change against the half step\n"
        "  results.md            the results page (docs/benchmark-results.md): the command,\n"
        "                        date, machine (CPU model, logical CPUs, memory, OS, OpenGL\n"
        "                        renderer, load) and build (Lumen version and git describe,\n"
        "                        compiler, build type, VTK); a table of lumen-raycast's\n"
        "                        speed-up over vtk-fixed at equal or lower error per scene\n"
        "                        and vtk-fixed setting; per scene a table (mean over views;\n"
        "                        max_abs the maximum), the speed-up lines, reference\n"
        "                        convergence, the per-view table and a link to its plot.\n"
        "                        Paths below --data-dir and --out read DATA/ and OUT/\n"
        "  pareto-SCENE.png      RMSE against median time, both log axes, a colour per series\n"
        "                        (mapper, and for the slicers +preint / no opacity correction)\n"
        "  SCENE-VIEW-MAPPER-TAG.png  each mapper and setting, first view only (TAG sN:\n"
        "                        spacing/N, sxN: spacing*N, nN / nNp: N slices without / with\n"
        "                        pre-integration, planes, planes-preint, planes-nooc)\n"
        "  SCENE-VIEW-reference.png  the reference of every view\n"
        "\n"
        "Progress goes to stdout. Needs an X display; without DISPLAY a private Xvfb is started.\n"
        "Exit status: 0 on success, 2 for a bad command line, 1 when a scene or rendering\n"
        "failed (the results of the others are still written).\n";
  return os.str();
}
