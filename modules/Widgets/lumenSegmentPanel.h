#ifndef lumenSegmentPanel_h
#define lumenSegmentPanel_h

#include <QWidget>

#include <vtkType.h>

#include <cstdint>
#include <memory>

class QAction;
class QCheckBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QSlider;
class QTableWidget;
class lumenBackgroundTask;
class lumenTransferFunctionEditor;
class vtkImageData;

namespace lumen
{
class LabelEditModel;
struct LabelLoad;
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
 * - Load labels… and Load table… read the file on a worker thread (a lumenBackgroundTask the
 *   panel owns, one load at a time): the status line says it is loading, a Cancel button abandons
 *   the read (the readers cannot stop), and the result is applied on the GUI thread when the read
 *   ends; a label map only if the model's volume is still the one it was read for (else it is
 *   dropped with a message). A failed, cancelled or dropped load leaves the labels, table and
 *   volume as they were.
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

  /**
   * What Load labels… does with the chosen file: starts reading it on the worker thread and
   * returns "", or returns the one-line error when it cannot start (no volume, a load already
   * running). loadFinished tells how it ended. The volume's geometry is copied for the
   * worker, which touches neither the model nor the volume.
   */
  QString startLoadLabels(const QString& path, bool resample = false);
  /** What Load table… does with the chosen file, the same way (the table is read on the worker). */
  QString startLoadTable(const QString& path);
  /** Whether a read begun by startLoadLabels or startLoadTable is running. */
  bool isLoading() const;
  /** The Cancel button: abandons the running read (loadFinished(false, ...) at once). */
  void cancelLoad();

  /** The selected segment's transfer-function editor. */
  lumenTransferFunctionEditor* transferFunctionEditor() const { return this->Editor; }

  QAction* undoAction() const { return this->UndoAction; }
  QAction* redoAction() const { return this->RedoAction; }

signals:
  void overlayOpacityChanged(double opacity);
  /** An edit was refused (a message for the status bar). */
  void errorOccurred(const QString& message);
  /** startLoadLabels or startLoadTable began a read. */
  void loadStarted();
  /**
   * A read begun by startLoadLabels or startLoadTable ended: applied, or not with the message
   * (the error, the cancel, or the volume that changed meanwhile).
   */
  void loadFinished(bool applied, const QString& message);

private:
  struct PendingLoad; // a running read: its file, kind, volume and result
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
  /** The GUI-thread part of a label load: the table's new segments, Model.Reset, the status. */
  QString ApplyLabels(const QString& path, const lumen::LabelLoad& load);
  /** Starts `pending`'s read (its Read) with the loading status and Cancel. */
  void StartRead(const std::shared_ptr<PendingLoad>& pending, const QString& label);
  void ReadEnded(bool ok, bool cancelled, const QString& error);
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
  QPushButton* LoadTableButton = nullptr;
  QPushButton* LoadLabelsButton = nullptr;
  QPushButton* CancelLoadButton = nullptr;
  lumenBackgroundTask* LoadTask = nullptr;
  std::shared_ptr<PendingLoad> Pending;
  QAction* UndoAction = nullptr;
  QAction* RedoAction = nullptr;
};

#endif
