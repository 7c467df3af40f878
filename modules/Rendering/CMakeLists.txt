find_package(OpenGL REQUIRED) # glDrawArrays is OpenGL 1.1, called directly (not through glew)
# private/: the ray caster's frame and walks, the per-sample kernels, the slicer's textures, labels
# and shared state, the scene's depth and lights, the segment classes: used by this module's
# sources only.
lumen_add_module(Rendering
  SOURCES
    lumenClassifier.cxx
    lumenEmptySpaceMap.cxx
    lumenImageQuad.cxx
    lumenPreIntegration.cxx
    lumenRayCastMapper.cxx
    lumenRayIntegrator.cxx
    lumenSliceDraw.cxx
    lumenSliceGeometry.cxx
    lumenSliceMapper.cxx
    lumenVisibleFootprint.cxx
    lumenVolumeGrid.cxx
    lumenVolumeMapperBase.cxx
    private/lumenLaneWalk.cxx
    private/lumenRayCastFrame.cxx
    private/lumenRayWalk.cxx
    private/lumenSceneDepth.cxx
    private/lumenSceneLights.cxx
    private/lumenSegmentClasses.cxx
    private/lumenSliceLabels.cxx
    private/lumenSliceTextures.cxx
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
