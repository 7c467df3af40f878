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
  target_compile_options(lumen_warnings INTERFACE -fsanitize=fuzzer-no-link,address
    -fno-omit-frame-pointer)
  target_link_options(lumen_warnings INTERFACE -fsanitize=address)
endif()
