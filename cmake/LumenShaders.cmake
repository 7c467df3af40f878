# lumen_embed_shaders(<target> <file.glsl>...)
#
# Turns each GLSL file into a header in the build tree, <name>.h, holding
# `constexpr const char* <name> = R"glsl(...)glsl";` (name: the file's name without .glsl), and
# adds the folder to the target's private include path. The header is regenerated whenever its
# .glsl changes. VTK's vtk_encode_string is internal to VTK's own build, hence this.
#
# Run as a script (cmake -DIN=... -DOUT=... -DNAME=... -P LumenShaders.cmake) it writes one header.
if(CMAKE_SCRIPT_MODE_FILE)
  file(READ "${IN}" source)
  string(FIND "${source}" ")glsl\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${IN}: contains the raw-string delimiter )glsl\"")
  endif()
  file(WRITE "${OUT}.tmp"
    "// Generated from ${IN} by cmake/LumenShaders.cmake; do not edit.\n"
    "#pragma once\n"
    "constexpr const char* ${NAME} = R\"glsl(${source})glsl\";\n")
  file(RENAME "${OUT}.tmp" "${OUT}")
  return()
endif()

set(LUMEN_SHADERS_SCRIPT "${CMAKE_CURRENT_LIST_FILE}")

function(lumen_embed_shaders target)
  set(dir "${CMAKE_CURRENT_BINARY_DIR}/shaders")
  set(headers "")
  foreach(glsl IN LISTS ARGN)
    get_filename_component(name "${glsl}" NAME_WE)
    get_filename_component(input "${glsl}" ABSOLUTE)
    set(output "${dir}/${name}.h")
    add_custom_command(OUTPUT "${output}"
      COMMAND ${CMAKE_COMMAND} -DIN=${input} -DOUT=${output} -DNAME=${name}
        -P "${LUMEN_SHADERS_SCRIPT}"
      DEPENDS "${input}" "${LUMEN_SHADERS_SCRIPT}"
      COMMENT "Embedding shader ${name}"
      VERBATIM)
    list(APPEND headers "${output}")
  endforeach()
  target_sources(${target} PRIVATE ${headers})
  target_include_directories(${target} PRIVATE "${dir}")
endfunction()
