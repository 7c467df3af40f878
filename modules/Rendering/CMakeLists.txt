find_package(OpenGL REQUIRED) # glDrawArrays is OpenGL 1.1, called directly (not through glew)
lumen_add_module(Rendering
  SOURCES
    lumenClassifier.cxx
    lumenEmptySpaceMap.cxx
    lumenVisibleFootprint.cxx
    lumenImageQuad.cxx
    lumenPreIntegration.cxx
    lumenRayCastFrame.cxx
    lumenRayCastMapper.cxx
    lumenLaneWalk.cxx
    lumenRayIntegrator.cxx
    lumenRayWalk.cxx
    lumenSceneDepth.cxx
    lumenSceneLights.cxx
    lumenSegmentClasses.cxx
    lumenSliceDraw.cxx
    lumenSliceGeometry.cxx
    lumenSliceLabels.cxx
    lumenSliceMapper.cxx
    lumenSliceTextures.cxx
    lumenVolumeGrid.cxx
    lumenVolumeMapperBase.cxx
  PUBLIC_LINK
    lumen::Core lumen::LabelMap VTK::RenderingCore VTK::RenderingVolume
  PRIVATE_LINK
    VTK::CommonMath VTK::CommonMisc VTK::RenderingOpenGL2 VTK::glew OpenGL::GL)
include(LumenShaders)
lumen_embed_shaders(lumenRendering shaders/lumenSliceVS.glsl shaders/lumenSliceFS.glsl
  shaders/lumenSliceResolveFS.glsl shaders/lumenSliceClassify.glsl shaders/lumenSliceLabelClassify.glsl
  shaders/lumenImageVS.glsl shaders/lumenImageFS.glsl)
include(LumenCpu)
lumen_cpu_flags(lumen_rendering_cpu_flags)
target_compile_options(lumenRendering PRIVATE ${lumen_rendering_cpu_flags})
