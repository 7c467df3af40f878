# Modules in dependency order: each links only modules listed before it.
add_subdirectory(Core)
add_subdirectory(IO)
add_subdirectory(Imaging)
add_subdirectory(LabelMap)
# Scene builders shared by tests, benchmarks and examples (no gtest; nothing in modules/ links it).
add_subdirectory(Scenes)
add_subdirectory(Rendering)
add_subdirectory(Logic)
add_subdirectory(Views)
if(LUMEN_BUILD_GUI)
  add_subdirectory(Widgets)
endif()
