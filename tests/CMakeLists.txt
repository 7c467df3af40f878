# Each GoogleTest case is its own ctest entry (gtest_discover_tests).
set(LUMEN_TEST_OUTPUT_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
set(LUMEN_BASELINE_DIR "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline")
file(MAKE_DIRECTORY ${LUMEN_TEST_OUTPUT_DIR})

add_library(lumenTestSupport STATIC lumenTestSupport.cxx)
target_include_directories(lumenTestSupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lumenTestSupport PUBLIC lumen::Views lumen::Scenes GTest::gtest VTK::TestingRendering
  VTK::IOImage VTK::vtksys PRIVATE lumen::warnings)
target_compile_definitions(lumenTestSupport PUBLIC
  LUMEN_DATA_DIR="${LUMEN_DATA_DIR}"
  LUMEN_TEST_OUTPUT_DIR="${LUMEN_TEST_OUTPUT_DIR}"
  LUMEN_BASELINE_DIR="${LUMEN_BASELINE_DIR}"
  LUMEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LUMEN_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")

# lumen_add_test_executable(<name> SOURCES ... [LINK ...] [PROPERTIES ...])
# Links lumenTestSupport (lumen::Views and what it brings), LINK (the Lumen modules and the VTK
# modules the test's own sources include) and registers the factory overrides of the VTK modules
# it links (lumen_vtk_autoinit).
function(lumen_add_test_executable name)
  cmake_parse_arguments(arg "" "" "SOURCES;LINK;PROPERTIES" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE lumenTestSupport GTest::gtest_main ${arg_LINK}
    lumen::warnings)
  lumen_vtk_autoinit(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${arg_PROPERTIES})
endfunction()

lumen_add_test_executable(lumenCoreTests SOURCES
  Core/TestCamera.cxx
  Core/TestPhantom.cxx
  Core/TestPreset.cxx
  Core/TestVolumeFileReader.cxx
  Core/TestGeometryPolicy.cxx
  Core/TestVTKMessageCapture.cxx
  LINK VTK::FiltersSources VTK::IOXML)
lumen_add_test_executable(lumenLogicTests SOURCES
  Logic/TestRenderArguments.cxx
  Logic/TestRenderingMethodRegistry.cxx
  Logic/TestPresetLibrary.cxx
  Logic/TestTransferFunctionEditing.cxx
  Logic/TestPresetCombinations.cxx)
# Mesa's driver allocates for the life of the process and is unloaded before LeakSanitizer can
# symbolize it, so under the sanitizers the OpenGL tests check memory errors but not leaks.
set(gl_test_environment "")
if(LUMEN_ENABLE_SANITIZERS)
  set(gl_test_environment ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
lumen_add_test_executable(lumenRenderTests SOURCES
  Views/TestBaselines.cxx
  Views/TestSceneReplacement.cxx
  Views/TestSliceSceneDirection.cxx
  Views/TestSamplingGuard.cxx
  PROPERTIES RUN_SERIAL TRUE TIMEOUT 600 ${gl_test_environment})
lumen_add_test_executable(lumenCommandLineTests SOURCES
  app/TestLumenRender.cxx
  app/TestGeometryCommands.cxx
  PROPERTIES TIMEOUT 300 ${gl_test_environment})
add_dependencies(lumenCommandLineTests lumen-render lumen-info lumen-convert lumen-segment)

# The ray caster's correctness: closed forms, invariances and extremes through RenderToImage
# (no display), agreement with vtk-gpu and baselines through lumen::RenderScene (a display).
lumen_add_test_executable(lumenRayCastTests SOURCES
  Rendering/lumenRayCastTestScene.cxx
  Rendering/TestOpacityCorrection.cxx
  Rendering/TestPreIntegration.cxx
  Rendering/TestRayCastPreIntegration.cxx
  Rendering/TestRayCastIntegral.cxx
  Rendering/TestRayCastInvariance.cxx
  Rendering/TestRayCastProjection.cxx
  Rendering/TestRayCastExtremes.cxx
  Rendering/TestRayCastBaselines.cxx
  Rendering/TestTransferFunction2D.cxx
  Rendering/TestRayCastDepth.cxx
  Rendering/TestRayCastDirection.cxx
  Rendering/TestIsoContourOpacity.cxx
  Rendering/TestRayCastInteraction.cxx
  Rendering/TestRayCastBoxEdges.cxx
  Rendering/TestImageQuad.cxx
  Rendering/TestRayCastFootprint.cxx
  Rendering/TestCompactVoxels.cxx
  Rendering/TestRayBundles.cxx
  LINK lumen::Rendering VTK::FiltersSources
  PROPERTIES TIMEOUT 300 ${gl_test_environment})

# The texture-slicing mapper: its proxy geometry (no display), its physics and limits on
# synthetic volumes, agreement with lumen-raycast, the 2D stacks' 45-degree jump, pre-integration
# and baselines, through OpenGL (a display).
lumen_add_test_executable(lumenSliceTests SOURCES
  Rendering/lumenBallError.cxx
  Rendering/lumenRayCastTestScene.cxx
  Rendering/lumenSliceTestSupport.cxx
  Rendering/TestSliceGeometry.cxx
  Rendering/TestSliceMapper.cxx
  Rendering/TestSliceAgreement.cxx
  Rendering/TestSliceLabels.cxx
  LINK lumen::Rendering lumen::LabelMap VTK::FiltersSources
  PROPERTIES TIMEOUT 300 ${gl_test_environment})

# Label maps: the segment table and label files (no display), and rendering with segments
# through the ray caster's RenderToImage and against vtk-gpu's label maps (a display).
lumen_add_test_executable(lumenLabelMapTests SOURCES
  LabelMap/TestSegmentTable.cxx
  LabelMap/TestLabelMapFile.cxx
  LINK lumen::LabelMap)
lumen_add_test_executable(lumenLabelRenderingTests SOURCES
  Rendering/lumenBallError.cxx
  Rendering/lumenRayCastTestScene.cxx
  Rendering/TestRayCastLabels.cxx
  LabelMap/TestGPULabelMap.cxx
  LINK lumen::Rendering lumen::LabelMap
  PROPERTIES TIMEOUT 300 ${gl_test_environment})

# The main window's label editing, headless (Logic): the edit model (apply, undo/redo, seeds)
# and the segmentation tools run through it; no display needed.
# It links only Logic and Scenes (not lumenTestSupport's Views), so it builds without OpenGL modules.
add_executable(lumenLabelEditTests
  Imaging/lumenVoxelValues.cxx
  Logic/TestLabelEditModel.cxx
  Logic/TestSegmentationTool.cxx)
target_include_directories(lumenLabelEditTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/Imaging)
target_link_libraries(lumenLabelEditTests PRIVATE lumen::Logic lumen::Scenes GTest::gtest_main
  lumen::warnings)
lumen_vtk_autoinit(lumenLabelEditTests)
gtest_discover_tests(lumenLabelEditTests DISCOVERY_TIMEOUT 60)

# Image metrics and the benchmark's plot writer (OpenCV inside lumen::Imaging); no display needed.
lumen_add_test_executable(lumenImagingTests SOURCES
  Imaging/TestImageMetrics.cxx
  Imaging/TestScatterPlot.cxx
  LINK lumen::Imaging)

# lumen-bench's options, results page and machine description on synthetic input (the
# benchmark's code is the library lumenBench, built with LUMEN_BUILD_BENCHMARKS); no display.
if(TARGET lumenBench)
  lumen_add_test_executable(lumenBenchTests SOURCES
    Benchmarks/lumenBenchTestRun.cxx
    Benchmarks/TestBenchMachine.cxx
    Benchmarks/TestBenchOptions.cxx
    Benchmarks/TestBenchReport.cxx
    LINK lumenBench)
  target_compile_definitions(lumenBenchTests PRIVATE
    LUMEN_TEST_PROJECT_VERSION="${PROJECT_VERSION}" LUMEN_TEST_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
endif()

# Segmentation (threshold, region growing, vesselness, morphology, components, split) on
# synthetic volumes (lumen::Scenes), and the lumen-segment command; no display needed.
lumen_add_test_executable(lumenSegmentationTests SOURCES
  Imaging/lumenVoxelValues.cxx
  Imaging/TestGaussianDerivatives.cxx
  Imaging/TestThreshold.cxx
  Imaging/TestRegionGrowing.cxx
  Imaging/TestVesselness.cxx
  Imaging/TestMorphology.cxx
  Imaging/TestConnectedComponents.cxx
  Imaging/TestSplit.cxx
  Imaging/TestSegmentationProgress.cxx
  Imaging/TestSegmentationMetrics.cxx
  Imaging/TestLumenSegmentCommand.cxx
  LINK lumen::Imaging lumen::IO lumenSyntheticDICOM)
lumen_use_private_headers(lumenSegmentationTests Imaging) # TestGaussianDerivatives
add_dependencies(lumenSegmentationTests lumen-segment)

# DICOM loading: synthetic series the tests write with GDCM (lumenSyntheticDICOM, also the
# fuzzer's seeds), the real data of LUMEN_DATA_DIR against GDCM's own tools, and the commands.
find_package(GDCM REQUIRED)
find_package(ZLIB REQUIRED)
add_library(lumenSyntheticDICOM STATIC IO/lumenSyntheticDICOM.cxx)
target_include_directories(lumenSyntheticDICOM PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/IO)
target_link_libraries(lumenSyntheticDICOM PRIVATE gdcmMSFF gdcmDSED gdcmCommon lumen::warnings)
lumen_add_test_executable(lumenIOTests SOURCES
  IO/lumenDICOMTestSupport.cxx
  IO/TestDICOMSynthetic.cxx
  IO/TestDICOMRealData.cxx
  IO/TestDICOMCommands.cxx
  IO/TestDICOMStructureCheck.cxx
  IO/TestDICOMBadFiles.cxx
  LINK lumenSyntheticDICOM lumen::IO gdcmMSFF gdcmDSED gdcmCommon ZLIB::ZLIB VTK::jsoncpp)
target_compile_definitions(lumenIOTests PRIVATE LUMEN_CMAKE_COMMAND="${CMAKE_COMMAND}")
# The stack geometry and the structure check are white-boxed.
lumen_use_private_headers(lumenIOTests IO)

# The Qt tests exist with the GUI only (LUMEN_BUILD_GUI).
if(LUMEN_BUILD_GUI)
# The DICOM series browser (Widgets) on synthetic scans, with Qt's offscreen platform.
# The segment panel and segmentation tools (offscreen Qt) and the MPR label overlay (a display).
# The worker thread behind the main window's loads and the segmentation tools.
lumen_add_test_executable(lumenWidgetsTests SOURCES
  Widgets/TestBackgroundTask.cxx
  Widgets/TestDICOMSeriesBrowser.cxx
  Widgets/TestRenderSettingsPanel.cxx
  Widgets/TestSegmentPanels.cxx
  Widgets/TestTransferFunctionEditor.cxx
  Imaging/lumenVoxelValues.cxx
  LINK lumenSyntheticDICOM lumen::Widgets lumen::IO
  PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen)
target_include_directories(lumenWidgetsTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/Imaging)

# The main window's File > Open DICOM, driven headless (offscreen Qt, its modal dialogs answered
# by a timer).
lumen_add_test_executable(lumenMainWindowTests SOURCES
  app/TestMainWindowDICOM.cxx
  IO/lumenDICOMTestSupport.cxx
  ${PROJECT_SOURCE_DIR}/app/lumen/lumenMainWindow.cxx
  LINK lumenSyntheticDICOM lumen::Widgets lumen::IO
  PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen)
set_target_properties(lumenMainWindowTests PROPERTIES AUTOMOC ON)
target_include_directories(lumenMainWindowTests PRIVATE ${PROJECT_SOURCE_DIR}/app/lumen
  ${CMAKE_CURRENT_SOURCE_DIR}/Widgets)
endif()
add_dependencies(lumenIOTests lumen-info lumen-convert lumen-render lumen-segment)

# The fuzz targets (tests/Fuzz, docs/testing.md "Fuzzing"): DICOM series assembly and decoding,
# the volume readers through lumen::ReadVolumeFile, the preset and segment-table parsers. With
# LUMEN_ENABLE_FUZZING (clang) each is a libFuzzer binary over code instrumented for coverage and
# the sanitizers; otherwise (GCC, CI) a replay driver runs the corpus and fixed mutations of it,
# each input in a child process under a time and memory limit. Either way ctest writes the
# corpus (synthetic files, or the shipped presets and tables) and makes one short, bounded run.
include(LumenFuzz)
add_library(lumenFuzzSupport STATIC Fuzz/lumenFuzzSupport.cxx Fuzz/lumenVolumeFuzzInput.cxx)
target_include_directories(lumenFuzzSupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/Fuzz)
target_link_libraries(lumenFuzzSupport PUBLIC lumen::IO PRIVATE ZLIB::ZLIB VTK::CommonCore
  VTK::CommonDataModel VTK::CommonMath lumen::warnings)
add_executable(lumenFuzzSeeds Fuzz/lumenFuzzSeeds.cxx Fuzz/lumenFuzzSeedFiles.cxx
  Fuzz/lumenFuzzVTISeeds.cxx)
target_link_libraries(lumenFuzzSeeds PRIVATE ZLIB::ZLIB VTK::IOXML VTK::IOCore
  VTK::CommonDataModel VTK::CommonCore lumen::warnings)
lumen_vtk_autoinit(lumenFuzzSeeds)
add_executable(lumenDICOMFuzzSeeds Fuzz/lumenDICOMFuzzSeeds.cxx)
target_link_libraries(lumenDICOMFuzzSeeds PRIVATE lumenSyntheticDICOM lumen::warnings)

set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR}/Fuzz)
lumen_add_fuzz_target(DICOMFuzz RUN_TEST DICOMFuzz.Run
  TARGET lumenDICOMFuzzer SOURCES Fuzz/lumenDICOMFuzzTarget.cxx
  SEEDS lumenDICOMFuzzSeeds
  KNOWN ${fuzz_dir}/known/dicom.txt
  REPLAY_ARGS --mutations 300 --seed 1)
# Per format: its seeds, its dictionary, and mutations that suit it (text headers, or the binary
# NIfTI header's fields), bounded so that each replay stays well under a minute.
foreach(format MetaImage NRRD VTI NIfTI)
  string(TOLOWER ${format} kind)
  set(replay_args --mutations 150 --seed 1 --timeout 5 --memory 2048)
  set(fuzzer_args -max_len=16384)
  if(format STREQUAL "NIfTI")
    list(APPEND replay_args --fields 544)
  else()
    list(APPEND replay_args --text)
  endif()
  lumen_add_fuzz_target(VolumeFuzz.${format}
    TARGET lumen${format}Fuzzer SOURCES Fuzz/lumen${format}FuzzTarget.cxx
    SEEDS lumenFuzzSeeds ${kind}
    DICT ${fuzz_dir}/${kind}.dict KNOWN ${fuzz_dir}/known/${kind}.txt
    REPLAY_ARGS ${replay_args} FUZZER_ARGS ${fuzzer_args})
endforeach()
lumen_add_fuzz_target(PresetFuzz
  TARGET lumenPresetFuzzer SOURCES Fuzz/lumenPresetFuzzTarget.cxx LINK VTK::RenderingCore
  SEEDS lumenFuzzSeeds presets ${PROJECT_SOURCE_DIR}/resources
  DICT ${fuzz_dir}/json.dict KNOWN ${fuzz_dir}/known/presets.txt
  REPLAY_ARGS --mutations 150 --seed 1 --timeout 5 --memory 2048 --text
  FUZZER_ARGS -max_len=65536)
lumen_add_fuzz_target(SegmentTableFuzz
  TARGET lumenSegmentTableFuzzer SOURCES Fuzz/lumenSegmentTableFuzzTarget.cxx LINK lumen::LabelMap
  SEEDS lumenFuzzSeeds segments ${PROJECT_SOURCE_DIR}/resources
  DICT ${fuzz_dir}/json.dict KNOWN ${fuzz_dir}/known/segments.txt
  REPLAY_ARGS --mutations 150 --seed 1 --timeout 5 --memory 2048 --text
  FUZZER_ARGS -max_len=65536)

# The installed package (tests/install/TestInstalledPackage.cmake): cmake --install into a prefix
# under the build tree, the installed lumen-render's resources, and examples/render-volume built
# against find_package(Lumen) and run. It needs the whole build (everything is installed). The
# sanitizer and fuzzing builds skip it: their libraries need instrumented consumers.
if(NOT LUMEN_ENABLE_SANITIZERS AND NOT LUMEN_ENABLE_FUZZING)
  add_executable(lumenImageCheck install/lumenImageCheck.cxx)
  target_link_libraries(lumenImageCheck PRIVATE VTK::IOImage VTK::CommonCore VTK::CommonDataModel
    lumen::warnings)
  set(with_gui OFF)
  if(LUMEN_BUILD_GUI)
    set(with_gui ON)
  endif()
  add_test(NAME InstalledPackage.RenderVolumeExample
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DWORK_DIR=${LUMEN_TEST_OUTPUT_DIR}/installed-package
      -DIMAGE_CHECK=$<TARGET_FILE:lumenImageCheck> -DGENERATOR=${CMAKE_GENERATOR}
      -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DCXX_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
      -DWITH_GUI=${with_gui} -P ${CMAKE_CURRENT_SOURCE_DIR}/install/TestInstalledPackage.cmake)
  set_tests_properties(InstalledPackage.RenderVolumeExample PROPERTIES TIMEOUT 300)
endif()

# Qt stays in the GUI: the command-line tools and benchmarks link no Qt library, checked on the
# command that linked each and on its ELF NEEDED entries (CheckNoQt.cmake, which says why both);
# the main window must link Qt, which shows that the check finds it where it is.
set(no_qt_targets lumen-render lumen-info lumen-convert lumen-segment)
if(LUMEN_BUILD_BENCHMARKS)
  list(APPEND no_qt_targets lumen-bench lumen-segment-bench lumen-dicom-bench)
endif()
set(qt_targets "")
if(LUMEN_BUILD_GUI)
  set(qt_targets lumen)
endif()
if(CMAKE_GENERATOR MATCHES "Makefiles" OR CMAKE_GENERATOR STREQUAL "Ninja")
  foreach(target IN LISTS no_qt_targets qt_targets)
    if(NOT TARGET ${target})
      continue()
    endif()
    if(CMAKE_GENERATOR STREQUAL "Ninja")
      file(RELATIVE_PATH output ${CMAKE_BINARY_DIR} ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${target})
      set(link_args -DLINK_COMMAND=${CMAKE_BINARY_DIR}/build.ninja -DNINJA_OUTPUT=${output})
    else()
      get_target_property(dir ${target} BINARY_DIR)
      set(link_args -DLINK_COMMAND=${dir}/CMakeFiles/${target}.dir/link.txt)
    endif()
    if(target IN_LIST qt_targets)
      set(name Link.Qt.${target})
      list(APPEND link_args -DEXPECT_QT=ON)
    else()
      set(name Link.NoQt.${target})
    endif()
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:${target}> ${link_args}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckNoQt.cmake)
  endforeach()
else()
  message(STATUS "Lumen: no Link.NoQt tests with the ${CMAKE_GENERATOR} generator")
endif()

# The volume-file header checks (MetaImage, NIfTI-1/2, NRRD, VTI) and the capped decompression,
# on synthetic files the tests write (lumenVolumeFileWriters); no display needed.
lumen_add_test_executable(lumenVolumeFileTests SOURCES
  IO/lumenVolumeFileWriters.cxx
  IO/TestMetaImageHeaders.cxx
  IO/TestNiftiHeaders.cxx
  IO/TestNrrdHeaders.cxx
  IO/TestReaderSupport.cxx
  IO/TestVTIHeaders.cxx
  LINK lumen::IO ZLIB::ZLIB VTK::IOXML)
lumen_use_private_headers(lumenVolumeFileTests IO)
