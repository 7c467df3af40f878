lumen_add_module(IO
  SOURCES
    lumenVolumeFileReader.cxx
  PUBLIC_LINK
    lumen::Core
  PRIVATE_LINK
    VTK::IOImage VTK::IOXML VTK::ImagingCore VTK::CommonMath VTK::CommonSystem)
