lumen_add_module(Core
  SOURCES
    lumenCamera.cxx
    lumenError.cxx
    lumenPhantom.cxx
    lumenPreset.cxx
    lumenRenderingCapabilities.cxx
    lumenVTKMessageCapture.cxx
    lumenVolumePropertyBuilder.cxx
  PUBLIC_LINK
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore
  PRIVATE_LINK
    VTK::CommonSystem VTK::jsoncpp)
