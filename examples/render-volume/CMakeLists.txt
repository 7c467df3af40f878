# render-volume: a plain VTK program that renders a volume with Lumen's CPU ray caster,
# built against an installed Lumen (docs/using-lumen.md):
#
#   cmake -S examples/render-volume -B build-example -DCMAKE_PREFIX_PATH=<Lumen's prefix>
#   cmake --build build-example
#   build-example/render-volume sphere.png
cmake_minimum_required(VERSION 3.20)
# Only C++: Lumen's package config enables C itself where VTK's config needs it.
project(LumenRenderVolume LANGUAGES CXX)

find_package(Lumen 0.1 REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOImage RenderingCore
  RenderingOpenGL2 RenderingVolume)

add_executable(render-volume main.cxx)
target_compile_features(render-volume PRIVATE cxx_std_17)
target_link_libraries(render-volume PRIVATE Lumen::Rendering Lumen::Views VTK::CommonCore
  VTK::CommonDataModel VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::RenderingVolume)
# Registers VTK's OpenGL implementations (vtkRenderWindow::New() gives an OpenGL window).
vtk_module_autoinit(TARGETS render-volume MODULES VTK::RenderingOpenGL2 VTK::RenderingVolume)
