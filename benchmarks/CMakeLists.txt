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
    lumen::Views lumen::Imaging VTK::vtksys)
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
