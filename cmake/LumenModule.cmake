include(LumenVTKAutoInit)

# lumen_add_module(<Name> SOURCES ... [PUBLIC_LINK ...] [PRIVATE_LINK ...])
#
# Declares the library target lumen<Name> (alias lumen::<Name>) from an explicit source list.
# Headers live beside the sources; the module folder is the public include directory. Headers in
# the module's private/ folder (with their sources) are implementation details: private/ is on
# the module's own include path only, and a white-box test adds it with
# lumen_use_private_headers(). cmake/LumenInstall.cmake installs every module (the LUMEN_MODULES
# property), its public headers in include/lumen.
function(lumen_add_module name)
  cmake_parse_arguments(arg "" "" "SOURCES;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
  set(target lumen${name})
  add_library(${target} STATIC ${arg_SOURCES})
  add_library(lumen::${name} ALIAS ${target})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/private)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/private)
    set_target_properties(${target} PROPERTIES LUMEN_PRIVATE_INCLUDE_DIR
      ${CMAKE_CURRENT_SOURCE_DIR}/private)
  endif()
  target_link_libraries(${target} PUBLIC ${arg_PUBLIC_LINK}
    PRIVATE ${arg_PRIVATE_LINK} $<BUILD_INTERFACE:lumen::warnings>)
  set_property(GLOBAL APPEND PROPERTY LUMEN_MODULES ${name})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # VTK's object-factory overrides (OpenGL2 implementations of rendering classes) register when a
  # translation unit that includes the module's headers is compiled with these definitions.
  # Only the module's own VTK dependencies: each must be linked for its overrides to resolve.
  set(vtk_modules ${arg_PUBLIC_LINK} ${arg_PRIVATE_LINK})
  list(FILTER vtk_modules INCLUDE REGEX "^VTK::")
  if(vtk_modules)
    vtk_module_autoinit(TARGETS ${target} MODULES ${vtk_modules})
  endif()
endfunction()

# lumen_use_private_headers(<target> <Name>...)
# Puts the private headers of lumen::<Name> (its private/ folder) on <target>'s include path:
# for tests that white-box a module's internals; nothing else includes them.
function(lumen_use_private_headers target)
  foreach(name IN LISTS ARGN)
    get_target_property(dir lumen${name} LUMEN_PRIVATE_INCLUDE_DIR)
    if(NOT dir)
      message(FATAL_ERROR "lumen_use_private_headers: lumen::${name} has no private headers")
    endif()
    target_include_directories(${target} PRIVATE ${dir})
  endforeach()
endfunction()

# lumen_add_executable(<name> SOURCES ... LINK ...)
# An executable in build/bin. It links what LINK names (Lumen modules, which bring their PUBLIC
# and PRIVATE VTK modules, and the VTK modules its own sources include), nothing more, and
# registers VTK's factory overrides for the VTK modules it links (lumen_vtk_autoinit).
function(lumen_add_executable name)
  cmake_parse_arguments(arg "" "" "SOURCES;LINK" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LINK} lumen::warnings)
  lumen_vtk_autoinit(${name})
endfunction()
