cmake_minimum_required(VERSION 3.20)
# VTK's CMake config needs the C language and MPI's C component found first.
project(Lumen VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(LUMEN_BUILD_TESTING "Build Lumen's tests" ON)
option(LUMEN_BUILD_GUI "Build the Qt main window (lumen)" ON)
option(LUMEN_BUILD_BENCHMARKS "Build lumen-bench, the speed/accuracy benchmark (not a test)" ON)
option(LUMEN_ENABLE_SANITIZERS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LUMEN_ENABLE_FUZZING
  "Clang only: instrument Lumen's code for libFuzzer and the sanitizers (LUMEN_FUZZ_SANITIZERS) and build the fuzz targets (tests/Fuzz) as libFuzzer binaries"
  OFF)
option(LUMEN_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
set(LUMEN_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data"
  CACHE PATH "Third-party test data (see its MANIFEST.md); tests skip when absent")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(LumenWarnings)
include(LumenModule)
include(LumenInstallDirs)

find_package(MPI COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonColor CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem
  CommonTransforms FiltersCore FiltersSources ImagingCore ImagingStatistics IOImage IOXML
  InteractionStyle RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2
  RenderingFreeType RenderingAnnotation RenderingImage TestingRendering jsoncpp vtksys
  OPTIONAL_COMPONENTS GUISupportQt RenderingQt)

# Private to the Imaging module (image metrics, plots).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)

if(LUMEN_BUILD_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets OpenGL)
endif()

add_subdirectory(modules)
add_subdirectory(app)
if(LUMEN_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# cmake --install: the commands, the resources, the libraries with their headers and the
# Lumen CMake package; cpack -G DEB: the Debian packages.
include(LumenInstall)
include(LumenPackage)

if(LUMEN_BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
