find_package(Threads REQUIRED) # lumenParallelFor

lumen_add_module(Core
  SOURCES
    lumenCamera.cxx
    lumenError.cxx
    lumenGeometryPolicy.cxx
    lumenMemoryLimit.cxx
    lumenParallelFor.cxx
    lumenPhantom.cxx
    lumenPreset.cxx
    lumenRenderingCapabilities.cxx
    lumenStderrCapture.cxx
    lumenTextFile.cxx
    lumenVTKMessageCapture.cxx
    lumenVolumePropertyBuilder.cxx
    lumenVoxelValueSummary.cxx
  PUBLIC_LINK
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore
  PRIVATE_LINK
    VTK::jsoncpp Threads::Threads)
