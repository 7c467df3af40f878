lumen_add_module(LabelMap
  SOURCES
    lumenGPULabelMapAdapter.cxx
    lumenLabelMap.cxx
    lumenSegmentTable.cxx
  PUBLIC_LINK
    lumen::Core lumen::IO VTK::CommonDataModel VTK::RenderingVolume
  PRIVATE_LINK
    VTK::CommonCore VTK::CommonMath VTK::IOImage VTK::RenderingCore VTK::jsoncpp)
