lumen_add_module(Scenes
  SOURCES
    lumenLabelScenes.cxx
    lumenSceneCameras.cxx
    lumenScenePhantoms.cxx
    lumenScenePresets.cxx
    lumenSceneVolumes.cxx
  PUBLIC_LINK
    lumen::Core lumen::LabelMap VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore)
