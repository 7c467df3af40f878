# lumen-bench: the speed/accuracy benchmark (ARCHITECTURE.md, "The benchmark"). It is not a ctest
# test: timings depend on the machine, so nothing here has a threshold. Its code is the library
# lumenBench, so that tests/Benchmarks can test the options and the report writer.
add_library(lumenBench STATIC
  lumen-bench/lumenBenchMachine.cxx
  lumen-bench/lumenBenchOptions.cxx
  lumen-bench/lumenBenchReport.cxx
  lumen-bench/lumenBenchRunner.cxx
  lumen-bench/lumenBenchScenes.cxx
  lumen-bench/lumenBenchSuite.cxx)
target_include_directories(lumenBench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lumen-bench
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(lumenBench PUBLIC lumen::Views lumen::Imaging lumen::Scenes VTK::vtksys
  PRIVATE lumen::warnings)
# The default --data-dir: the same third-party data folder the tests use.
target_compile_definitions(lumenBench PRIVATE LUMEN_DATA_DIR="${LUMEN_DATA_DIR}")

# What the results page states about the build: Lumen's version and `git describe` (refreshed at
# every build), the compiler, the build type and the rendering core's instruction set (the
# -march option modules/Rendering compiles with, from cmake/LumenCpu.cmake).
set(lumen_git_header "${CMAKE_CURRENT_BINARY_DIR}/lumenBenchGitDescribe.h")
add_custom_target(lumenBenchGitDescribe
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${lumen_git_header}
    -P ${PROJECT_SOURCE_DIR}/cmake/LumenGitDescribe.cmake
  BYPRODUCTS ${lumen_git_header}
  COMMENT "git describe for lumen-bench's results page" VERBATIM)
add_dependencies(lumenBench lumenBenchGitDescribe)
get_target_property(lumen_rendering_options lumenRendering COMPILE_OPTIONS)
set(lumen_rendering_arch "the compiler's default")
if(lumen_rendering_options)
  list(FILTER lumen_rendering_options INCLUDE REGEX "^-march=")
  if(lumen_rendering_options)
    list(GET lumen_rendering_options 0 lumen_rendering_arch)
  endif()
endif()
target_compile_definitions(lumenBench PRIVATE LUMEN_VERSION="${PROJECT_VERSION}"
  LUMEN_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  LUMEN_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  LUMEN_RENDERING_ARCH="${lumen_rendering_arch}")

lumen_add_executable(lumen-bench
  SOURCES
    lumen-bench/main.cxx
  LINK
    lumenBench)

# lumen-segment-bench: segmentation quality (Dice, surface distance) against references.
lumen_add_executable(lumen-segment-bench
  SOURCES
    lumen-segment-bench/main.cxx
    lumen-segment-bench/lumenSegmentBenchCases.cxx
  LINK
    lumen::Imaging lumen::IO)
target_include_directories(lumen-segment-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/lumen-segment-bench)
target_compile_definitions(lumen-segment-bench PRIVATE LUMEN_DATA_DIR="${LUMEN_DATA_DIR}"
  LUMEN_CMAKE_COMMAND="${CMAKE_COMMAND}")

# lumen-dicom-bench: DICOM series load time, Lumen's loader against vtkGDCMImageReader
# (libvtkgdcm-dev, the comparison peer, linked only here); the synthetic series is written with
# the tests' GDCM writer (tests/, so only with LUMEN_BUILD_TESTING).
if(LUMEN_BUILD_TESTING)
  find_library(LUMEN_VTKGDCM_LIBRARY NAMES vtkgdcm-9.1 vtkgdcm REQUIRED)
  find_path(LUMEN_VTKGDCM_INCLUDE_DIR vtkGDCMImageReader.h PATH_SUFFIXES gdcm-3.0/vtk-9.1 REQUIRED)
  lumen_add_executable(lumen-dicom-bench
    SOURCES
      lumen-dicom-bench/main.cxx
    LINK
      lumen::IO lumenSyntheticDICOM ${LUMEN_VTKGDCM_LIBRARY} VTK::IOImage VTK::CommonCore
      VTK::CommonDataModel)
  target_include_directories(lumen-dicom-bench SYSTEM PRIVATE ${LUMEN_VTKGDCM_INCLUDE_DIR}
    ${GDCM_INCLUDE_DIRS})
  target_compile_definitions(lumen-dicom-bench PRIVATE LUMEN_DATA_DIR="${LUMEN_DATA_DIR}"
    LUMEN_CMAKE_COMMAND="${CMAKE_COMMAND}")
endif()
