# lumen_warnings: an interface target that carries the project's warning and sanitizer flags.
add_library(lumen_warnings INTERFACE)
add_library(lumen::warnings ALIAS lumen_warnings)
# -Wshadow=local is GCC's; clang's nearest is -Wshadow-uncaptured-local.
target_compile_options(lumen_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>
  $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>
  $<$<CXX_COMPILER_ID:Clang>:-Wshadow-uncaptured-local>
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wnull-dereference>)
if(LUMEN_WARNINGS_AS_ERRORS)
  target_compile_options(lumen_warnings INTERFACE -Werror)
endif()
if(LUMEN_ENABLE_SANITIZERS)
  target_compile_options(lumen_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(lumen_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(LUMEN_ENABLE_FUZZING)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LUMEN_ENABLE_FUZZING needs clang (configure with CC=clang CXX=clang++)")
  endif()
  # Coverage instrumentation for libFuzzer and AddressSanitizer on every Lumen target, so that
  # the fuzzer sees and checks the code under test, not only its own entry point.
  # LUMEN_FUZZ_SANITIZERS: AddressSanitizer and UndefinedBehaviorSanitizer (every report ends the
  # process, a finding); vptr and function checks are off, since VTK, GDCM and the system
  # libraries they meet are not instrumented.
  set(LUMEN_FUZZ_SANITIZERS "address,undefined" CACHE STRING
    "Sanitizers of the fuzzing build (LUMEN_ENABLE_FUZZING), for -fsanitize=")
  set(fuzz_sanitizer_flags -fsanitize=${LUMEN_FUZZ_SANITIZERS})
  if(LUMEN_FUZZ_SANITIZERS MATCHES "undefined")
    list(APPEND fuzz_sanitizer_flags -fno-sanitize=vptr,function -fno-sanitize-recover=all)
  endif()
  target_compile_options(lumen_warnings INTERFACE -fsanitize=fuzzer-no-link ${fuzz_sanitizer_flags}
    -fno-omit-frame-pointer)
  target_link_options(lumen_warnings INTERFACE ${fuzz_sanitizer_flags})
endif()
