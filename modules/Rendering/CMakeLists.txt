lumen_add_module(Rendering
  SOURCES
    lumenClassifier.cxx
    lumenEmptySpaceMap.cxx
    lumenPreIntegration.cxx
    lumenRayCastMapper.cxx
    lumenRayIntegrator.cxx
    lumenVolumeGrid.cxx
  PUBLIC_LINK
    lumen::Core lumen::LabelMap VTK::RenderingCore VTK::RenderingVolume
  PRIVATE_LINK
    VTK::CommonMath VTK::CommonSystem VTK::RenderingVolumeOpenGL2 VTK::RenderingOpenGL2)
include(LumenCpu)
lumen_cpu_flags(lumen_rendering_cpu_flags)
target_compile_options(lumenRendering PRIVATE ${lumen_rendering_cpu_flags})
