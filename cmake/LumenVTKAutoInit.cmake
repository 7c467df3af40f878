# lumen_vtk_autoinit(<target>)
#
# Registers VTK's object-factory overrides for the VTK modules <target> links: vtk_module_autoinit
# over the VTK:: items of its own link list and of every Lumen library it links, transitively
# (PUBLIC and PRIVATE links alike: Lumen's modules are static, so their private VTK modules are
# linked into the executable too). Imported targets other than VTK's (Qt, GTest, OpenCV, GDCM)
# are not walked. vtk_module_autoinit registers only the implementations named in MODULES (it does
# not follow VTK's own dependencies), so a target that renders links VTK::RenderingOpenGL2 (and
# VTK::RenderingVolumeOpenGL2 for VTK's volume mappers) through a Lumen module or its own list;
# lumen::Views carries them for every scene it renders.
#
# The walk is deferred to the end of the top-level directory, when every target of the closure
# exists with its final link list (test support libraries are declared after some tests).
function(lumen_vtk_autoinit target)
  cmake_language(EVAL CODE
    "cmake_language(DEFER DIRECTORY [[${PROJECT_SOURCE_DIR}]] CALL _lumen_vtk_autoinit_now [[${target}]])")
endfunction()

# The VTK modules that <target> links, directly or through non-imported targets.
function(lumen_linked_vtk_modules out target)
  get_target_property(stack ${target} LINK_LIBRARIES)
  if(NOT stack)
    set(stack "")
  endif()
  set(seen "")
  set(modules "")
  while(stack)
    list(POP_FRONT stack item)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" item "${item}")
    if(item IN_LIST seen)
      continue()
    endif()
    list(APPEND seen "${item}")
    if(item MATCHES "^VTK::")
      list(APPEND modules "${item}")
    elseif(TARGET "${item}")
      get_target_property(aliased "${item}" ALIASED_TARGET)
      if(aliased)
        set(item "${aliased}")
      endif()
      get_target_property(imported "${item}" IMPORTED)
      if(NOT imported)
        get_target_property(links "${item}" INTERFACE_LINK_LIBRARIES)
        if(links)
          list(APPEND stack ${links})
        endif()
      endif()
    endif()
  endwhile()
  set(${out} "${modules}" PARENT_SCOPE)
endfunction()

function(_lumen_vtk_autoinit_now target)
  lumen_linked_vtk_modules(modules ${target})
  if(modules)
    vtk_module_autoinit(TARGETS ${target} MODULES ${modules})
  endif()
endfunction()
