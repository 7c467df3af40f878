lumen_add_module(Logic
  SOURCES
    lumenLabelEditModel.cxx
    lumenOptionParsing.cxx
    lumenPresetLibrary.cxx
    lumenRenderArguments.cxx
    lumenRenderSettings.cxx
    lumenRenderingMethodRegistry.cxx
    lumenScalarHistogram.cxx
    lumenSegmentTransferFunction.cxx
    lumenSegmentationTool.cxx
    lumenTransferFunctionEditing.cxx
  PUBLIC_LINK
    lumen::Core lumen::IO lumen::Imaging lumen::LabelMap VTK::CommonCore VTK::CommonDataModel
  PRIVATE_LINK
    VTK::vtksys)
target_compile_definitions(lumenLogic PRIVATE LUMEN_PRESET_DIR="${LUMEN_PRESET_DIR}"
  LUMEN_SEGMENTS_DIR="${PROJECT_SOURCE_DIR}/resources/segments")
