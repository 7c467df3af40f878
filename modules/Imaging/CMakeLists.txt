# OpenCV is linked privately: no OpenCV type appears in the headers, users see vtkImageData.
# lumen::IO for lumen::Cancelled and ParallelFor, shared with the loaders (progress and cancel).
lumen_add_module(Imaging
  SOURCES
    lumenConnectedComponents.cxx
    lumenDistanceTransform.cxx
    lumenGaussianDerivatives.cxx
    lumenImageMetrics.cxx
    lumenImagingProgress.cxx
    lumenMorphology.cxx
    lumenRegionGrowing.cxx
    lumenScatterPlot.cxx
    lumenSegmentationMetrics.cxx
    lumenSplit.cxx
    lumenThreshold.cxx
    lumenVesselness.cxx
    lumenVoxelGrid.cxx
  PUBLIC_LINK
    lumen::Core lumen::IO VTK::CommonDataModel
  PRIVATE_LINK
    ${OpenCV_LIBS})
