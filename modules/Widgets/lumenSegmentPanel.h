#ifndef lumenSegmentPanel_h
#define lumenSegmentPanel_h

#include <QWidget>

#include <vtkType.h>

#include <cstdint>

class QAction;
class QCheckBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QSlider;
class QTableWidget;
class lumenTransferFunctionEditor;
class vtkImageData;

namespace lumen
{
class LabelEditModel;
struct Preset;
}

/**
 * The segment panel: the segments of a lumen::LabelEditModel and their per-segment transfer
 * functions. It only drives the model (every edit is one of the model's undo steps) and shows
 * what the model holds; the owner renders the model's labels and table.
 *
 * - The list: one row per segment with visibility (check box), display colour (click: a colour
 *   dialog; it also becomes the transfer function's one colour), id, name (editable) and voxel
 *   count. Add makes a segment with the next free id; Remove deletes it and clears its voxels.
 * - For the selected segment: its peak opacity (lumen::SetPeakOpacity), its opacity ramp from
 *   Lower to Upper (lumen::SetOpacityRamp: editing it replaces the opacity points by the ramp),
 *   shading on or off, and its colour and opacity points in a lumenTransferFunctionEditor over
 *   the histogram of the segment's voxels (on the whole volume's value axis; the whole volume's
 *   when the segment has none) and its gradient-opacity points over the whole volume's gradient
 *   magnitudes. An editor gesture (a drag, once released; an add, a removal, a
 *   colour) is one undo step; the list's display colour stays as it is.
 * - Undo and Redo (the model's history; the actions carry the step's name), the MPR overlay's
 *   opacity (overlayOpacityChanged), and Load/Save of segment tables (JSON) and label maps
 *   (NRRD, MHA, NIfTI, VTI; loading one starts a new history and adds a segment for each label
 *   the table lacks, shown when the table was empty, else hidden; "resample" takes a map on another
 * grid by nearest label, such as TotalSegmentator's NIfTI with its flipped rows and slices).
 */
class lumenSegmentPanel : public QWidget
{
  Q_OBJECT

public:
  explicit lumenSegmentPanel(lumen::LabelEditModel& model, QWidget* parent = nullptr);
  ~lumenSegmentPanel() override;

  /** The selected segment's id, 0 when none. */
  std::uint16_t selectedSegment() const;
  /** Selects the row of this segment (no change when the id is not listed). */
  void selectSegment(std::uint16_t id);

  /** What the colour dialog does for a row: lumen::SetSegmentColor, one undo step. */
  void setSegmentColor(std::uint16_t id, const QColor& color);

  /** Load/Save without the file dialogs; each returns "" or the one-line error. */
  QString loadTable(const QString& path);
  QString saveTable(const QString& path) const;
  /** `resample`: nearest-label resampling of a map on another grid (else that is an error). */
  QString loadLabels(const QString& path, bool resample = false);
  QString saveLabels(const QString& path) const;

  /** The selected segment's transfer-function editor. */
  lumenTransferFunctionEditor* transferFunctionEditor() const { return this->Editor; }

  QAction* undoAction() const { return this->UndoAction; }
  QAction* redoAction() const { return this->RedoAction; }

signals:
  void overlayOpacityChanged(double opacity);
  /** An edit was refused (a message for the status bar). */
  void errorOccurred(const QString& message);

private:
  /** The selected segment's opacity, ramp, shading and point editor, with the histogram note. */
  QGroupBox* CreateTransferFunctionBox();
  /** The undo and redo actions, with their shortcuts, and the buttons that trigger them. */
  void CreateUndoActions(QPushButton* undo, QPushButton* redo);
  /** The table, Add and Remove, the transfer function controls and the overlay slider. */
  void ConnectSegmentControls();
  void Refresh(unsigned changes);
  void RefreshEditor();
  void CellChanged(int row, int column);
  void CellClicked(int row, int column);
  void EditSelected(const char* what, int field);
  void EditPoints(const lumen::Preset& edited);
  void RefreshHistogram();
  void ChooseAndLoad(bool table);
  void ChooseAndSave(bool table);

  lumen::LabelEditModel& Model;
  int Observer = 0;
  bool Updating = false;
  QTableWidget* Table = nullptr;
  QPushButton* AddButton = nullptr;
  QPushButton* RemoveButton = nullptr;
  QDoubleSpinBox* Peak = nullptr;
  QDoubleSpinBox* Lower = nullptr;
  QDoubleSpinBox* Upper = nullptr;
  QCheckBox* Shade = nullptr;
  lumenTransferFunctionEditor* Editor = nullptr;
  QLabel* HistogramNote = nullptr;
  std::uint16_t HistogramSegment = 0;
  vtkImageData* GradientImage = nullptr; // whose gradient histogram the editor shows
  vtkMTimeType GradientImageTime = 0;
  QSlider* Overlay = nullptr;
  QCheckBox* Resample = nullptr;
  QLabel* Status = nullptr;
  QAction* UndoAction = nullptr;
  QAction* RedoAction = nullptr;
};

#endif
