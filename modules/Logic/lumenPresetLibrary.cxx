#include "lumenPresetLibrary.h"

#include "lumenError.h"
#include "lumenResourceDirectory.h"

#include <vtksys/Directory.hxx>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cstdlib>
#include <set>

namespace
{
bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}

lumen::PresetLibrary::PresetLibrary()
{
  if (const char* env = std::getenv("LUMEN_PRESET_PATH"))
  {
    for (const auto& dir : vtksys::SystemTools::SplitString(env, ':'))
    {
      if (!dir.empty())
      {
        this->Dirs.push_back(dir);
      }
    }
  }
  this->Dirs.push_back(ShippedResourceDirectory("presets"));
}

lumen::PresetLibrary::PresetLibrary(std::vector<std::string> directories)
  : Dirs(std::move(directories))
{
}

std::vector<std::string> lumen::PresetLibrary::Names() const
{
  std::set<std::string> names;
  for (const auto& dir : this->Dirs)
  {
    vtksys::Directory listing;
    if (!listing.Load(dir))
    {
      continue;
    }
    for (unsigned long i = 0; i < listing.GetNumberOfFiles(); ++i)
    {
      const std::string file = listing.GetFile(i);
      if (EndsWith(file, ".json"))
      {
        names.insert(file.substr(0, file.size() - 5));
      }
    }
  }
  return { names.begin(), names.end() };
}

lumen::Preset lumen::PresetLibrary::Load(const std::string& nameOrFile) const
{
  if (EndsWith(nameOrFile, ".json") || nameOrFile.find('/') != std::string::npos)
  {
    // Named after its file when it names itself not, so that messages can name it.
    Preset preset = ReadPresetFile(nameOrFile);
    if (preset.Name.empty())
    {
      preset.Name = vtksys::SystemTools::GetFilenameWithoutLastExtension(nameOrFile);
    }
    return preset;
  }
  for (const auto& dir : this->Dirs)
  {
    const std::string path = dir + "/" + nameOrFile + ".json";
    if (vtksys::SystemTools::FileExists(path, true))
    {
      Preset preset = ReadPresetFile(path);
      if (preset.Name.empty())
      {
        preset.Name = nameOrFile;
      }
      return preset;
    }
  }
  std::string known;
  for (const auto& name : this->Names())
  {
    known += (known.empty() ? "" : ", ") + name;
  }
  throw lumen::Error("unknown preset '" + nameOrFile + "' (known: " + known + ")");
}

std::string lumen::SegmentTablePath(const std::string& nameOrFile)
{
  const bool file = nameOrFile.find('/') != std::string::npos ||
    (nameOrFile.size() >= 5 && nameOrFile.compare(nameOrFile.size() - 5, 5, ".json") == 0);
  return file ? nameOrFile : ShippedResourceDirectory("segments") + "/" + nameOrFile + ".json";
}
