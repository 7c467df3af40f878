# lumen-bench: the speed/accuracy benchmark (ARCHITECTURE.md, "The benchmark"). It is not a ctest
# test: timings depend on the machine, so nothing here has a threshold.
lumen_add_executable(lumen-bench
  SOURCES
    lumen-bench/main.cxx
    lumen-bench/lumenBenchOptions.cxx
    lumen-bench/lumenBenchReport.cxx
    lumen-bench/lumenBenchRunner.cxx
    lumen-bench/lumenBenchScenes.cxx
    lumen-bench/lumenBenchSuite.cxx
  LINK
    lumen::Views lumen::Imaging lumen::Scenes VTK::vtksys)
target_include_directories(lumen-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/lumen-bench)
# The default --data-dir: the same third-party data folder the tests use.
target_compile_definitions(lumen-bench PRIVATE LUMEN_DATA_DIR="${LUMEN_DATA_DIR}")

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
