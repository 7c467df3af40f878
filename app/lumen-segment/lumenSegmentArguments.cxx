#include "lumenSegmentArguments.h"

#include "lumenError.h"

#include <algorithm>

namespace
{
const std::vector<std::string> ImageInput = { "--input", "--phantom", "--series", "--out" };
const std::vector<std::string> LabelInput = { "--labels", "--select", "--out", "--label" };
}

const std::vector<std::string>& lumen::SegmentOperations()
{
  static const std::vector<std::string> operations = { "threshold", "window", "grow", "vesselness",
    "dilate", "erode", "open", "close", "fill-holes", "components", "keep-largest",
    "remove-islands", "split" };
  return operations;
}

std::vector<std::string> lumen::SegmentOptionsOf(const std::string& op)
{
  std::vector<std::string> o;
  auto add = [&o](const std::vector<std::string>& more)
  { o.insert(o.end(), more.begin(), more.end()); };
  if (op == "threshold")
  {
    add(ImageInput);
    add({ "--lower", "--upper", "--label" });
  }
  else if (op == "window")
  {
    add(ImageInput);
    add({ "--center", "--width", "--label" });
  }
  else if (op == "grow")
  {
    add(ImageInput);
    add({ "--seed", "--seed-mm", "--lower", "--upper", "--confidence", "--iterations",
      "--initial-radius", "--connectivity", "--label" });
  }
  else if (op == "vesselness")
  {
    add(ImageInput);
    add({ "--scales", "--alpha", "--beta", "--c", "--scale-out" });
  }
  else if (op == "dilate" || op == "erode" || op == "open" || op == "close")
  {
    add(LabelInput);
    add({ "--radius", "--shape" });
  }
  else if (op == "fill-holes")
  {
    add(LabelInput);
  }
  else if (op == "components")
  {
    add({ "--labels", "--select", "--out", "--connectivity" });
  }
  else if (op == "keep-largest")
  {
    add(LabelInput);
    add({ "--connectivity", "--count" });
  }
  else if (op == "remove-islands")
  {
    add(LabelInput);
    add({ "--connectivity", "--min-voxels", "--min-volume" });
  }
  else if (op == "split")
  {
    add(ImageInput);
    add({ "--labels", "--select", "--seed", "--seed-mm", "--gradient-scale", "--connectivity" });
  }
  if (std::find(o.begin(), o.end(), "--label") != o.end())
  {
    add({ "--into", "--mode" }); // the result applied into a label map (LabelEditModel)
  }
  return o;
}

bool lumen::IsRepeatableSegmentOption(const std::string& option)
{
  return option == "--seed" || option == "--seed-mm";
}

const std::string& lumen::SegmentArguments::Required(const std::string& option) const
{
  const auto it = this->Options.find(option);
  if (it == this->Options.end())
  {
    throw Error(this->Operation + ": " + option + " is required (see --help)");
  }
  return it->second.front();
}

std::string lumen::SegmentArguments::Optional(
  const std::string& option, const std::string& fallback) const
{
  const auto it = this->Options.find(option);
  return it == this->Options.end() ? fallback : it->second.front();
}

lumen::SegmentArguments lumen::ParseSegmentArguments(int argc, char* argv[])
{
  SegmentArguments a;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h")
    {
      a.Help = true;
      continue;
    }
    if (arg.rfind("--", 0) != 0)
    {
      if (!a.Operation.empty())
        throw Error(arg + ": unexpected argument (one OPERATION only)");
      const auto& ops = SegmentOperations();
      if (std::find(ops.begin(), ops.end(), arg) == ops.end())
        throw Error(arg + ": unknown operation (see --help)");
      a.Operation = arg;
      continue;
    }
    if (arg == "--phantom")
    {
      // A flag: the embedded phantom (lumen::MakePhantom) instead of --input.
      if (a.Options.count(arg))
        throw Error(arg + ": given more than once");
      a.Options[arg].push_back("");
      continue;
    }
    if (i + 1 >= argc || std::string(argv[i + 1]).empty())
      throw Error(arg + ": missing value");
    if (a.Options.count(arg) && !IsRepeatableSegmentOption(arg))
      throw Error(arg + ": given more than once");
    a.Options[arg].push_back(argv[++i]);
  }
  if (a.Help)
    return a;
  if (a.Operation.empty())
    throw Error("missing OPERATION (see --help)");
  const auto allowed = SegmentOptionsOf(a.Operation);
  for (const auto& [option, values] : a.Options)
  {
    if (std::find(allowed.begin(), allowed.end(), option) == allowed.end())
      throw Error(option + ": unknown option for " + a.Operation + " (see --help)");
  }
  // The inputs an operation reads are required here, so that missing ones are usage errors.
  for (const std::string input : { "--input", "--labels", "--out" })
  {
    const bool takes = std::find(allowed.begin(), allowed.end(), input) != allowed.end();
    if (takes && !a.Has(input) && !(input == "--input" && a.Has("--phantom")))
      throw Error(a.Operation + ": " + input + " is required");
  }
  if (a.Has("--phantom") && (a.Has("--input") || a.Has("--series")))
    throw Error("--phantom: not with --input or --series");
  return a;
}

const char* lumen::SegmentUsage()
{
  return "usage: lumen-segment OPERATION [options] --out FILE.(mha|vti)\n"
         "Image operations (--input PATH [--series UID|INDEX]: a volume file or DICOM;\n"
         "or --phantom: the embedded CT-angiography phantom):\n"
         "  threshold   --lower V --upper V            label where lower <= value <= upper\n"
         "  window      --center V --width V           the same for [center -+ width/2],\n"
         "                                             clipped to the data range\n"
         "  grow        --seed I,J,K | --seed-mm X,Y,Z (repeatable; voxel index or world mm)\n"
         "              and --lower V --upper V, or --confidence K [--iterations N]\n"
         "              [--initial-radius VOXELS] (mean -+ K sigma of the region, re-estimated\n"
         "              N times; defaults 4 and 1); [--connectivity 6|26] (default 6)\n"
         "  vesselness  [--scales MM,MM,...] (default 1,2,3) [--alpha A] [--beta B] (0.5)\n"
         "              [--c C] (default: half the largest Hessian norm)\n"
         "              [--scale-out FILE] (the scale of the maximum); --out is float\n"
         "  split       --labels MASK [--select N] --seed I,J,K:LABEL | --seed-mm X,Y,Z:LABEL\n"
         "              (at least two labels) [--gradient-scale MM] (default: the smallest\n"
         "              spacing) [--connectivity 6|26]: seeded watershed on the gradient\n"
         "Label operations (--labels FILE [--select N]: foreground is label N, default every\n"
         "non-zero voxel):\n"
         "  dilate, erode, open, close  --radius MM [--shape ball|box] (default ball)\n"
         "  fill-holes                  background not connected to the border becomes label\n"
         "  components                  [--connectivity 6|26]: uint16, 1 = largest\n"
         "  keep-largest                [--count N] (default 1) [--connectivity 6|26]\n"
         "  remove-islands              --min-voxels N | --min-volume MM3 [--connectivity 6|26]\n"
         "Every operation but vesselness, components and split takes [--label N] (1..255,\n"
         "default 1), the value written; components and split write their own labels.\n"
         "Those operations also take --into LABELS [--mode add|replace|remove] (default\n"
         "add): the result goes into segment N of that label map (its other labels kept;\n"
         "add takes the voxels, replace also clears N's other voxels, remove clears N's\n"
         "voxels in the result), and --out gets the whole map.\n"
         "Errors: one line on stderr; exit 2 for a bad command line, 1 for other failures.\n";
}
