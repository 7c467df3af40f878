# private/: the MPR view's cursor and seed markers, used only by lumenSliceViewWidget; the
# segment panel's label-map load parts (lumenLabelLoad).
lumen_add_module(Widgets
  SOURCES
    lumenBackgroundTask.cxx
    lumenDICOMSeriesBrowser.cxx
    lumenPresetComboBox.cxx
    lumenRenderSettingsPanel.cxx
    lumenSegmentPanel.cxx
    lumenSegmentationToolPanel.cxx
    lumenSliceInteractorStyle.cxx
    lumenSliceViewWidget.cxx
    lumenTransferFunctionEditor.cxx
    lumenTransferFunctionPanel.cxx
    lumenVolumeViewWidget.cxx
    private/lumenLabelLoad.cxx
    private/lumenSeedMarkers.cxx
    private/lumenSliceCursor.cxx
  PUBLIC_LINK
    lumen::Views lumen::IO Qt5::Widgets VTK::GUISupportQt
  PRIVATE_LINK
    VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources
    VTK::InteractionStyle VTK::RenderingAnnotation VTK::RenderingCore VTK::RenderingFreeType
    VTK::RenderingOpenGL2)
set_target_properties(lumenWidgets PROPERTIES AUTOMOC ON)
