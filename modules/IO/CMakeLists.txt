# GDCM is private: nothing outside this module includes a GDCM header.
find_package(GDCM REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)

lumen_add_module(IO
  SOURCES
    lumenDICOMCodestreamCheck.cxx
    lumenDICOMGeometry.cxx
    lumenDICOMPixelDecoder.cxx
    lumenDICOMScanner.cxx
    lumenDICOMSeriesLoader.cxx
    lumenDICOMStructureCheck.cxx
    lumenDICOMTags.cxx
    lumenParallelFor.cxx
    lumenStderrCapture.cxx
    lumenVolumeFileReader.cxx
    lumenVolumeFileWriter.cxx
    lumenVolumeLoader.cxx
  PUBLIC_LINK
    lumen::Core
  PRIVATE_LINK
    gdcmMSFF gdcmDSED gdcmCommon Threads::Threads ZLIB::ZLIB
    VTK::IOImage VTK::IOXML VTK::ImagingCore VTK::CommonMath VTK::CommonSystem)
