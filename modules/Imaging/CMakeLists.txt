# OpenCV is linked privately: no OpenCV type appears in the headers, users see vtkImageData.
# lumen::Cancelled and ParallelFor come from Core, shared with IO's loaders (progress and cancel).
# private/: the distance transform, the flood loop and the Gaussian derivatives, used only by
# this module's sources (the derivatives are white-boxed by tests/Imaging).
lumen_add_module(Imaging
  SOURCES
    lumenConnectedComponents.cxx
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
    private/lumenDistanceTransform.cxx
    private/lumenGaussianDerivatives.cxx
  PUBLIC_LINK
    lumen::Core VTK::CommonCore VTK::CommonDataModel
  PRIVATE_LINK
    VTK::CommonMath ${OpenCV_LIBS})
