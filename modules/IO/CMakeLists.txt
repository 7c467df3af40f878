# GDCM is private: nothing outside this module includes a GDCM header.
find_package(GDCM REQUIRED)
find_package(ZLIB REQUIRED)

# private/: the decoder, tag access, frame conversion, stack geometry and resampling, and the
# structure check (the element walker and the codestream checks), the volume-file header checks
# (lumen*Header, lumenHeaderCheck, lumenCappedInflate, lumenReaderSupport), used only by this
# module's sources (and white-boxed by tests/IO).
lumen_add_module(IO
  SOURCES
    lumenDICOMScanner.cxx
    lumenDICOMSeriesLoader.cxx
    private/lumenDICOMCodestreamCheck.cxx
    private/lumenDICOMGeometry.cxx
    private/lumenDICOMPixelDecoder.cxx
    private/lumenDICOMStructureCheck.cxx
    private/lumenDICOMTags.cxx
    private/lumenCappedInflate.cxx
    private/lumenHeaderCheck.cxx
    private/lumenMetaImageHeader.cxx
    private/lumenNiftiHeader.cxx
    private/lumenNrrdHeader.cxx
    private/lumenReaderSupport.cxx
    private/lumenVTIHeader.cxx
    lumenVolumeFileReader.cxx
    lumenVolumeFileWriter.cxx
    lumenVolumeLoader.cxx
  PUBLIC_LINK
    lumen::Core VTK::CommonCore VTK::CommonDataModel
  PRIVATE_LINK
    gdcmMSFF gdcmDSED gdcmCommon ZLIB::ZLIB
    VTK::CommonMath VTK::IOImage VTK::IOXML VTK::ImagingCore)
