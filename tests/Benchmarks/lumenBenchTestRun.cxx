#include "lumenBenchTestRun.h"

#include <fstream>
#include <sstream>

namespace
{
lumen::BenchRow Row(const std::string& scene, const std::string& view, const std::string& mapper,
  const std::string& setting, double step, double ms, double rmse)
{
  lumen::BenchRow row;
  row.Scene = scene;
  row.View = view;
  row.Mapper = mapper;
  row.Setting = setting;
  row.Series = mapper;
  row.SampleDistance = step;
  row.MedianMilliseconds = ms;
  row.Milliseconds = { ms };
  row.Error.RMSE = rmse;
  row.Error.MaxAbsError = 2.0 * rmse;
  row.Error.PSNR = 30.0;
  row.Error.SSIM = 0.99;
  return row;
}

lumen::SceneInfo Scene(const std::string& name, const std::string& preset,
  const std::string& source, const std::string& grid)
{
  lumen::SceneInfo scene;
  scene.Name = name;
  scene.Preset = preset;
  scene.Source = source;
  scene.Grid = grid;
  return scene;
}
}

lumen::test::BenchTestRun lumen::test::MakeBenchTestRun()
{
  BenchTestRun t;
  BenchRun& run = t.Run;
  run.CommandLine = "build/bin/lumen-bench --out /x/out --scenes box,ball,gone";
  run.Date = "2026-01-02 03:04 UTC";
  run.DataDirectory = "/data";
  run.OutputDirectory = "/x/out";
  run.Size = { { 64, 48 } };
  run.Frames = 3;
  run.Rounds = 2;
  run.Seconds = 90.0;
  run.LoadAtStart = "0.10 0.20 0.30";
  run.LoadAtEnd = "1.10 1.20 1.30";
  run.Mappers = { "lumen-raycast", "vtk-fixed" };
  MachineInfo& m = run.Machine;
  m.Cores = 4;
  m.CPU = "Test CPU 9000";
  m.Memory = "15.5 GiB";
  m.OS = "Test OS 1, Linux 6.1.0 x86_64";
  m.OpenGL = "test renderer";
  m.VTK = "9.1.0";
  m.Lumen = "0.1.0 (git abc1234)";
  m.Compiler = "GNU 12.2.0";
  m.BuildType = "Release";
  m.RenderingArch = "-march=x86-64-v3";
  const SceneInfo box =
    Scene("box", "box-preset", "/data/box.vti", "8×8×8 voxels of 1×1×1 mm, short");
  const SceneInfo ball =
    Scene("ball", "ball-preset", "/x/out/data/ball.mha", "4×4×4 voxels of 1×1×1 mm, float");
  SceneInfo gone;
  gone.Name = "gone";
  gone.Skipped = true;
  gone.Note = "/data/gone.vti not found";
  run.Scenes = { box, ball, gone };

  // box: the means over its two views are lumen-raycast spacing*4 5 ms / RMSE 0.02 and
  // spacing/1 20 ms / 0.004; vtk-fixed spacing*4 15 ms / 0.03 and spacing/1 30 ms / 0.003.
  t.Rows = { Row("box", "anterior", "lumen-raycast", "spacing*4", 4.0, 4.0, 0.01),
    Row("box", "lateral", "lumen-raycast", "spacing*4", 4.0, 6.0, 0.03),
    Row("box", "anterior", "lumen-raycast", "spacing/1", 1.0, 20.0, 0.004),
    Row("box", "lateral", "lumen-raycast", "spacing/1", 1.0, 20.0, 0.004),
    Row("box", "anterior", "vtk-fixed", "spacing*4", 4.0, 15.0, 0.03),
    Row("box", "lateral", "vtk-fixed", "spacing*4", 4.0, 15.0, 0.03),
    Row("box", "anterior", "vtk-fixed", "spacing/1", 1.0, 30.0, 0.003),
    Row("box", "lateral", "vtk-fixed", "spacing/1", 1.0, 30.0, 0.003),
    // ball: equal error, 1.5x.
    Row("ball", "anterior", "lumen-raycast", "spacing*4", 4.0, 10.0, 0.01),
    Row("ball", "anterior", "vtk-fixed", "spacing*4", 4.0, 15.0, 0.01) };
  for (const char* view : { "anterior", "lateral" })
  {
    ReferenceRow r;
    r.Scene = "box";
    r.View = view;
    r.SampleDistance = 0.0625;
    r.Milliseconds = 1000.0;
    r.CheckSampleDistance = 0.03125;
    r.CheckMilliseconds = 2000.0;
    r.Change.RMSE = 0.0002;
    t.References.push_back(r);
  }
  return t;
}

std::string lumen::test::ReadText(const std::string& path)
{
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
