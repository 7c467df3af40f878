lumen_add_module(Widgets
  SOURCES
    lumenBackgroundTask.cxx
    lumenDICOMSeriesBrowser.cxx
    lumenPresetComboBox.cxx
    lumenRenderSettingsPanel.cxx
    lumenSeedMarkers.cxx
    lumenSegmentPanel.cxx
    lumenSegmentationToolPanel.cxx
    lumenSliceCursor.cxx
    lumenSliceInteractorStyle.cxx
    lumenSliceViewWidget.cxx
    lumenTransferFunctionEditor.cxx
    lumenTransferFunctionPanel.cxx
    lumenVolumeViewWidget.cxx
  PUBLIC_LINK
    lumen::Views lumen::IO Qt5::Widgets VTK::GUISupportQt VTK::RenderingQt
  PRIVATE_LINK
    VTK::InteractionStyle VTK::RenderingAnnotation VTK::RenderingFreeType VTK::FiltersSources)
set_target_properties(lumenWidgets PROPERTIES AUTOMOC ON)
