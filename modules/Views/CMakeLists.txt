find_package(X11 REQUIRED)
# RenderingOpenGL2 and RenderingVolumeOpenGL2: the OpenGL implementations behind the render
# windows and VTK's mappers this module creates (factory overrides, registered by every target
# that links Views). RenderingFreeType and InteractionStyle: no source here includes them; they
# are the text and interactor-style overrides that lumen-bench and the rendering tests registered
# when every target linked all of VTK (lumen-render did not: its main.cxx includes no rendering
# header), kept so that every window Views opens has the same factories.
lumen_add_module(Views
  SOURCES
    lumenBatchRender.cxx
    lumenBuiltinRenderingMethods.cxx
    lumenHeadlessDisplay.cxx
    lumenSliceScene.cxx
    lumenVolumeScene.cxx
  PUBLIC_LINK
    lumen::Logic lumen::Rendering VTK::RenderingCore VTK::RenderingVolume VTK::RenderingOpenGL2
    VTK::RenderingVolumeOpenGL2 VTK::RenderingImage
  PRIVATE_LINK
    VTK::CommonMath VTK::CommonMisc VTK::IOImage VTK::vtksys X11::X11
    VTK::RenderingFreeType VTK::InteractionStyle)
