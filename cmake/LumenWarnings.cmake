# lumen_warnings: an interface target that carries the project's warning and sanitizer flags.
add_library(lumen_warnings INTERFACE)
add_library(lumen::warnings ALIAS lumen_warnings)
target_compile_options(lumen_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference>)
if(LUMEN_WARNINGS_AS_ERRORS)
  target_compile_options(lumen_warnings INTERFACE -Werror)
endif()
if(LUMEN_ENABLE_SANITIZERS)
  target_compile_options(lumen_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(lumen_warnings INTERFACE -fsanitize=address,undefined)
endif()
