#include "lumenBenchScenes.h"

#include "lumenError.h"
#include "lumenScenePhantoms.h"
#include "lumenVolumeFileReader.h"
#include "lumenVolumeLoader.h"

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtksys/Process.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <utility>

namespace
{
// The settings of the given divisors: spacing*N for divisors below 1, spacing/N otherwise.
std::vector<lumen::BenchSetting> SpacingSettings(const std::vector<double>& divisors)
{
  std::vector<lumen::BenchSetting> v;
  for (const double divisor : divisors)
  {
    lumen::BenchSetting s;
    const std::string n = std::to_string(int((divisor < 1.0 ? 1.0 / divisor : divisor) + 0.5));
    s.Label = std::string("spacing") + (divisor < 1.0 ? "*" : "/") + n;
    s.FileTag = (divisor < 1.0 ? "sx" : "s") + n;
    s.Divisor = divisor;
    v.push_back(s);
  }
  return v;
}
}

const std::vector<lumen::BenchSetting>& lumen::BenchSettings()
{
  static const std::vector<BenchSetting> settings = SpacingSettings({ 0.25, 0.5, 1.0, 2.0, 4.0 });
  return settings;
}

const std::vector<lumen::BenchSetting>& lumen::LumenRaycastBenchSettings()
{
  static const std::vector<BenchSetting> settings = []
  {
    // Steps between the powers of two as well (12, 10, 7, 6, 5 and 3 times the spacing): the
    // speed-up at equal or lower error takes the fastest setting whose error is at most
    // vtk-fixed's, and with only powers of two that setting's error can be far below it.
    std::vector<BenchSetting> v = SpacingSettings({ 1.0 / 16.0, 1.0 / 12.0, 0.1, 0.125, 1.0 / 7.0,
      1.0 / 6.0, 0.2, 0.25, 1.0 / 3.0, 0.5, 1.0, 2.0, 4.0 });
    // Pre-integration at the powers of two.
    for (BenchSetting s : SpacingSettings({ 1.0 / 16.0, 0.125, 0.25, 0.5, 1.0, 2.0, 4.0 }))
    {
      s.Label += "+preint";
      s.FileTag += "p";
      s.PreIntegration = true;
      s.Series = " +preint";
      v.push_back(s);
    }
    return v;
  }();
  return settings;
}

const std::vector<int>& lumen::DefaultBenchSliceCounts()
{
  static const std::vector<int> counts = { 32, 64, 128, 256, 512, 1024 };
  return counts;
}

std::vector<lumen::BenchSetting> lumen::SliceCountSettings(
  const std::vector<int>& counts, bool preIntegration)
{
  std::vector<BenchSetting> settings;
  for (const bool pre : { false, true })
  {
    if (pre && !preIntegration)
    {
      break;
    }
    for (const int count : counts)
    {
      BenchSetting s;
      s.Label = "slices=" + std::to_string(count) + (pre ? "+preint" : "");
      s.FileTag = "n" + std::to_string(count) + (pre ? "p" : "");
      s.Slices = count;
      s.PreIntegration = pre;
      s.Series = pre ? " +preint" : "";
      settings.push_back(s);
    }
  }
  return settings;
}

std::vector<lumen::BenchSetting> lumen::VoxelPlaneSettings(
  bool preIntegration, bool opacityCorrectionSwitch)
{
  std::vector<BenchSetting> settings(1);
  settings[0].Label = "voxel-planes";
  settings[0].FileTag = "planes";
  if (preIntegration)
  {
    BenchSetting s;
    s.Label = "voxel-planes+preint";
    s.FileTag = "planes-preint";
    s.PreIntegration = true;
    s.Series = " +preint";
    settings.push_back(s);
  }
  if (opacityCorrectionSwitch)
  {
    BenchSetting s;
    s.Label = "voxel-planes+no-opacity-correction";
    s.FileTag = "planes-nooc";
    s.OpacityCorrection = false;
    s.Series = " no opacity correction";
    settings.push_back(s);
  }
  return settings;
}

double lumen::SmallestSpacing(vtkImageData* image)
{
  const double* s = image->GetSpacing();
  return std::min({ s[0], s[1], s[2] });
}

const std::vector<std::string>& lumen::BenchSceneNames()
{
  static const std::vector<std::string> names = { "phantom", "aneurism", "aorta", "abdomen" };
  return names;
}

namespace
{
// Runs tar -xJf archive -C directory; returns "" or why it failed.
std::string Extract(const std::string& archive, const std::string& directory)
{
  vtksys::SystemTools::MakeDirectory(directory);
  const char* command[] = { "tar", "-xJf", archive.c_str(), "-C", directory.c_str(), nullptr };
  vtksysProcess* process = vtksysProcess_New();
  vtksysProcess_SetCommand(process, command);
  vtksysProcess_SetOption(process, vtksysProcess_Option_HideWindow, 1);
  vtksysProcess_Execute(process);
  // tar's messages are not wanted on the benchmark's output; discard what it prints.
  char* data = nullptr;
  int length = 0;
  while (vtksysProcess_WaitForData(process, &data, &length, nullptr) != vtksysProcess_Pipe_None)
  {
  }
  vtksysProcess_WaitForExit(process, nullptr);
  const int state = vtksysProcess_GetState(process);
  const int code = state == vtksysProcess_State_Exited ? vtksysProcess_GetExitValue(process) : -1;
  vtksysProcess_Delete(process);
  if (state != vtksysProcess_State_Exited || code != 0)
  {
    return "tar -xJf " + archive + " -C " + directory + " failed";
  }
  return "";
}

// The scenes whose data comes from an archive in DATA.
struct ArchivedScene
{
  const char* Name;
  const char* Archive;
  const char* Member; // the file or folder the scene loads, inside the archive
  const char* Preset;
};

const ArchivedScene* FindArchivedScene(const std::string& name)
{
  // The vmtk aorta angiogram; the upper-abdomen CT (DICOM, JPEG 2000) shows its organs and body
  // wall with ct-soft-tissue (ct-angio leaves little but ribs and spine).
  static const ArchivedScene scenes[] = {
    { "aorta", "vessel-aorta-vmtk.tar.xz", "vessel-aorta-vmtk/aorta.mha", "cta-aorta" },
    { "abdomen", "ct-abdomen-totalseg.tar.xz", "ct-abdomen-totalseg/dicom", "ct-soft-tissue" },
  };
  for (const ArchivedScene& s : scenes)
  {
    if (name == s.Name)
    {
      return &s;
    }
  }
  return nullptr;
}

// Extracts DATA/`archive` into `workDirectory` and returns the path of `member` in it, or "" with
// why not in `note` (the archive missing, tar failing, the member absent).
std::string ExtractMember(const std::string& dataDirectory, const std::string& archive,
  const std::string& member, const std::string& workDirectory, std::string& note)
{
  const std::string path = dataDirectory + "/" + archive;
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    note = path + " not found";
    return "";
  }
  note = Extract(path, workDirectory);
  if (!note.empty())
  {
    return "";
  }
  const std::string extracted = workDirectory + "/" + member;
  if (!vtksys::SystemTools::FileExists(extracted))
  {
    note = path + " holds no " + member;
    return "";
  }
  return extracted;
}

// vtkFixedPointVolumeRayCastMapper in VTK 9.1 ignores vtkImageData's direction matrix while
// the other mappers honour it, so they would render different scenes. The benchmark compares
// mappers, not anatomy: every mapper gets the same axis-aligned grid (same origin and spacing).
std::string DropDirection(vtkSmartPointer<vtkImageData>& volume)
{
  if (volume->GetDirectionMatrix()->IsIdentity())
  {
    return "";
  }
  auto aligned = vtkSmartPointer<vtkImageData>::New();
  aligned->ShallowCopy(volume);
  aligned->SetDirectionMatrix(1, 0, 0, 0, 1, 0, 0, 0, 1);
  volume = aligned;
  return "direction matrix replaced by the identity (vtk-fixed ignores it in VTK 9.1)";
}
}

lumen::BenchScene lumen::LoadBenchScene(
  const std::string& name, const std::string& dataDirectory, const std::string& workDirectory)
{
  BenchScene scene;
  scene.Name = name;
  if (name == "phantom")
  {
    scene.PresetName = "ct-angio";
    scene.Source = "lumen::MakePhantom()";
    scene.Volume = scenes::SharedPhantom().Image;
  }
  else if (name == "aneurism")
  {
    scene.PresetName = "ra-vessels";
    scene.Source = dataDirectory + "/aneurism.vti";
    if (!vtksys::SystemTools::FileExists(scene.Source, true))
    {
      scene.Note = scene.Source + " not found";
      return scene;
    }
    scene.Volume = ReadVolumeFile(scene.Source);
  }
  else if (const ArchivedScene* archived = FindArchivedScene(name))
  {
    scene.PresetName = archived->Preset;
    scene.Source =
      ExtractMember(dataDirectory, archived->Archive, archived->Member, workDirectory, scene.Note);
    if (scene.Source.empty())
    {
      return scene;
    }
    // A MetaImage file, or a DICOM folder through Lumen's DICOM loader.
    scene.Volume = LoadVolume(scene.Source).Image;
  }
  else
  {
    throw lumen::Error("--scenes: unknown scene '" + name + "'");
  }
  scene.Note = DropDirection(scene.Volume);
  return scene;
}
