lumen_add_module(Rendering
  SOURCES
    lumenClassifier.cxx
    lumenEmptySpaceMap.cxx
    lumenRayCastMapper.cxx
    lumenRayIntegrator.cxx
    lumenVolumeGrid.cxx
  PUBLIC_LINK
    lumen::Core VTK::RenderingCore VTK::RenderingVolume
  PRIVATE_LINK
    VTK::CommonMath VTK::CommonSystem VTK::RenderingVolumeOpenGL2 VTK::RenderingOpenGL2)
