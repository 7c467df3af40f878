# lumen_add_fuzz_target(<name>
#   TARGET <executable> SOURCES <target sources...> [LINK <libraries...>]
#   SEEDS <command...>  [DICT <file>] [KNOWN <file>]
#   [REPLAY_ARGS <args...>] [FUZZER_ARGS <args...>] [RUN_TEST <test name>])
#
# One fuzz target (a source defining LLVMFuzzerTestOneInput) and its ctest entries:
# - <name>.Seeds runs the SEEDS command with the corpus folder appended
#   (${LUMEN_TEST_OUTPUT_DIR}/<executable>-corpus) and sets up the fixture the run needs;
# - the run (<name>.Replay, or RUN_TEST): with LUMEN_ENABLE_FUZZING (clang) the executable is a
#   libFuzzer binary (-fsanitize=fuzzer plus the sanitizers of LUMEN_FUZZ_SANITIZERS) and the run
#   is 2000 inputs from the corpus (FUZZER_ARGS added, failing inputs kept as
#   Testing/Temporary/<executable>-crash-* and so on); otherwise it links the replay driver
#   (tests/Fuzz/lumenFuzzReplay.cxx), and the run is the corpus and its deterministic mutations,
#   each input in a child process under a time and memory limit (REPLAY_ARGS added; KNOWN lists
#   the findings expected on the current code).
# DICT is a libFuzzer dictionary, also the replay's tokens. The target links lumenFuzzSupport
# (tests/Fuzz/lumenFuzzSupport.h), LINK and lumen::warnings.
function(lumen_add_fuzz_target name)
  cmake_parse_arguments(arg "" "TARGET;DICT;KNOWN;RUN_TEST"
    "SOURCES;LINK;SEEDS;REPLAY_ARGS;FUZZER_ARGS" ${ARGN})
  set(corpus "${LUMEN_TEST_OUTPUT_DIR}/${arg_TARGET}-corpus")
  set(run_test ${name}.Replay)
  if(arg_RUN_TEST)
    set(run_test ${arg_RUN_TEST})
  endif()
  set(dict_args "")
  if(LUMEN_ENABLE_FUZZING)
    add_executable(${arg_TARGET} ${arg_SOURCES})
    target_compile_options(${arg_TARGET} PRIVATE -fsanitize=fuzzer,${LUMEN_FUZZ_SANITIZERS})
    target_link_options(${arg_TARGET} PRIVATE -fsanitize=fuzzer,${LUMEN_FUZZ_SANITIZERS})
    if(arg_DICT)
      set(dict_args -dict=${arg_DICT})
    endif()
    set(command ${arg_TARGET} -runs=2000 -max_total_time=20 -rss_limit_mb=1024 -timeout=10
      -artifact_prefix=${LUMEN_TEST_OUTPUT_DIR}/${arg_TARGET}- ${dict_args} ${arg_FUZZER_ARGS}
      ${corpus})
    set(environment
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/Fuzz/lsan.supp:print_suppressions=0")
  else()
    # The driver (its main() calls the target's LLVMFuzzerTestOneInput), compiled once.
    if(NOT TARGET lumenFuzzReplayDriver)
      add_library(lumenFuzzReplayDriver STATIC ${PROJECT_SOURCE_DIR}/tests/Fuzz/lumenFuzzReplay.cxx
        ${PROJECT_SOURCE_DIR}/tests/Fuzz/lumenFuzzMutations.cxx)
      target_link_libraries(lumenFuzzReplayDriver PRIVATE lumenFuzzSupport lumen::warnings)
    endif()
    add_executable(${arg_TARGET} ${arg_SOURCES})
    target_link_libraries(${arg_TARGET} PRIVATE lumenFuzzReplayDriver)
    if(arg_DICT)
      set(dict_args --dict ${arg_DICT})
    endif()
    set(known_args "")
    if(arg_KNOWN)
      set(known_args --known ${arg_KNOWN})
    endif()
    set(command ${arg_TARGET} ${dict_args} ${known_args} ${arg_REPLAY_ARGS} ${corpus})
    set(environment "")
  endif()
  target_include_directories(${arg_TARGET} PRIVATE ${PROJECT_SOURCE_DIR}/tests/Fuzz)
  target_link_libraries(${arg_TARGET} PRIVATE lumenFuzzSupport ${arg_LINK} lumen::warnings)
  lumen_vtk_autoinit(${arg_TARGET})
  add_test(NAME ${name}.Seeds COMMAND ${arg_SEEDS} ${corpus})
  set_tests_properties(${name}.Seeds PROPERTIES FIXTURES_SETUP ${arg_TARGET}_corpus)
  add_test(NAME ${run_test} COMMAND ${command})
  set_tests_properties(${run_test} PROPERTIES FIXTURES_REQUIRED ${arg_TARGET}_corpus TIMEOUT 120
    ENVIRONMENT "${environment}")
endfunction()
