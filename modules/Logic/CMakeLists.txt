lumen_add_module(Logic
  SOURCES
    lumenLabelEditModel.cxx
    lumenOptionParsing.cxx
    lumenPresetLibrary.cxx
    lumenRenderArguments.cxx
    lumenRenderSettings.cxx
    lumenRenderingMethodRegistry.cxx
    lumenResourceDirectory.cxx
    lumenScalarHistogram.cxx
    lumenSegmentTransferFunction.cxx
    lumenSegmentationTool.cxx
    lumenTransferFunctionEditing.cxx
  PUBLIC_LINK
    lumen::Core lumen::IO lumen::Imaging lumen::LabelMap VTK::CommonCore VTK::CommonDataModel
  PRIVATE_LINK
    VTK::vtksys)
# Shipped presets and segment tables are found relative to the executable
# (cmake/LumenInstallDirs.cmake).
set_source_files_properties(lumenResourceDirectory.cxx PROPERTIES
  COMPILE_DEFINITIONS LUMEN_RESOURCE_DIR_FROM_BIN="${LUMEN_RESOURCE_DIR_FROM_BIN}")
