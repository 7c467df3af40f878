# OpenCV is linked privately: no OpenCV type appears in the headers, users see vtkImageData.
lumen_add_module(Imaging
  SOURCES
    lumenImageMetrics.cxx
    lumenScatterPlot.cxx
  PUBLIC_LINK
    lumen::Core VTK::CommonDataModel
  PRIVATE_LINK
    ${OpenCV_LIBS})
