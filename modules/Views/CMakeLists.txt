find_package(X11 REQUIRED)
lumen_add_module(Views
  SOURCES
    lumenBatchRender.cxx
    lumenBuiltinRenderingMethods.cxx
    lumenHeadlessDisplay.cxx
    lumenSliceScene.cxx
    lumenVolumeScene.cxx
  PUBLIC_LINK
    lumen::Logic lumen::Rendering VTK::RenderingCore VTK::RenderingVolume VTK::RenderingOpenGL2
    VTK::RenderingVolumeOpenGL2 VTK::RenderingImage VTK::ImagingCore
  PRIVATE_LINK
    VTK::IOImage VTK::CommonSystem VTK::vtksys X11::X11)
