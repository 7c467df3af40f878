# lumen_add_module(<Name> SOURCES ... [PUBLIC_LINK ...] [PRIVATE_LINK ...])
#
# Declares the library target lumen<Name> (alias lumen::<Name>) from an explicit source list.
# Headers live beside the sources; the module folder is the public include directory.
# cmake/LumenInstall.cmake installs every module (the LUMEN_MODULES property), headers in
# include/lumen.
function(lumen_add_module name)
  cmake_parse_arguments(arg "" "" "SOURCES;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
  set(target lumen${name})
  add_library(${target} STATIC ${arg_SOURCES})
  add_library(lumen::${name} ALIAS ${target})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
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

# lumen_add_executable(<name> SOURCES ... LINK ...)
# An executable in build/bin with VTK's module auto-initialisation. It links every VTK module the
# project found (the explicit list in the top-level CMakeLists.txt), so that each module whose
# factory overrides autoinit registers is linked.
function(lumen_add_executable name)
  cmake_parse_arguments(arg "" "" "SOURCES;LINK" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LINK} ${VTK_LIBRARIES} lumen::warnings)
  vtk_module_autoinit(TARGETS ${name} MODULES ${VTK_LIBRARIES})
endfunction()
