add_subdirectory(lumen-render)
if(LUMEN_BUILD_GUI)
  add_subdirectory(lumen)
endif()
