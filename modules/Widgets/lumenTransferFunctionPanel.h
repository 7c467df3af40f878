#ifndef lumenTransferFunctionPanel_h
#define lumenTransferFunctionPanel_h

#include "lumenPreset.h"

#include <QWidget>

#include <functional>
#include <memory>

class QLabel;
class QPushButton;
class lumenBackgroundTask;
class lumenTransferFunctionEditor;
class vtkImageData;

/**
 * The main window's "Transfer function" dock: a lumenTransferFunctionEditor on the 3D view's
 * preset over the histogram of the volume's scalars (256 bins, lumen::ComputeScalarHistogram)
 * and of its gradient magnitudes up to their 0.99 quantile (128 bins),
 * with Save preset… (lumen::WritePreset; ParsePreset reads it back, lumen-render --preset and
 * the shipped-preset loader take the file) and Load preset… (lumen::ReadPresetFile).
 *
 * Every edit goes through the applier (setApplier: the owner renders the 3D view with it) once
 * the gesture ends (the editor's editFinished: a drag when it is released, an add, a removal, a
 * colour), not at each mouse move: re-rendering takes seconds on a CPU ray caster. When the
 * applier throws lumen::Error, the editor returns to the last preset that was applied and the
 * panel shows the message.
 *
 * Load preset… reads the file on a worker thread (a lumenBackgroundTask the panel owns; a preset at
 * the control-point limits takes a few hundred ms to parse): the status says it is loading, a
 * Cancel button abandons the read, and the preset is applied on the GUI thread once read. A failed
 * or cancelled load changes nothing.
 */
class lumenTransferFunctionPanel : public QWidget
{
  Q_OBJECT

public:
  using Applier = std::function<void(const lumen::Preset&)>;

  explicit lumenTransferFunctionPanel(QWidget* parent = nullptr);
  ~lumenTransferFunctionPanel() override;

  /** What an edit does: renders the preset or throws lumen::Error. */
  void setApplier(Applier applier);
  /** The preset in force (chosen elsewhere, such as by the preset selector); no applier call. */
  void setPreset(const lumen::Preset& preset);
  /** The preset the editor shows. */
  const lumen::Preset& preset() const;
  /** The histogram of this volume's scalars becomes the editor's background (nullptr: none). */
  void setImage(vtkImageData* image);

  /** Writes the edited preset to `path` named after the file's base name; "" or the error. */
  QString savePreset(const QString& path);
  /** Reads a preset file and applies it; "" or the error (then nothing changes). */
  QString loadPreset(const QString& path);
  /**
   * What Load preset… does with the chosen file: starts reading it on the worker thread and
   * returns "", or the one-line error when a load is running already. presetLoadFinished tells
   * how it ended.
   */
  QString startLoadPreset(const QString& path);
  bool isLoadingPreset() const;
  /** The Cancel button: abandons the running read (presetLoadFinished(false, ...) at once). */
  void cancelLoadPreset();

  lumenTransferFunctionEditor* editor() const { return this->Editor; }

signals:
  /** A read begun by startLoadPreset ended: applied, or not with the one-line message. */
  void presetLoadFinished(bool applied, const QString& message);

private:
  void Apply(const lumen::Preset& preset);
  /** The GUI-thread part of a load: the applier and the editor; "" or the error. */
  QString ApplyLoaded(const lumen::Preset& preset);
  void PresetRead(bool ok, bool cancelled, const QString& error);

  lumenTransferFunctionEditor* Editor = nullptr;
  QLabel* Status = nullptr;
  QPushButton* LoadButton = nullptr;
  QPushButton* CancelLoadButton = nullptr;
  lumenBackgroundTask* LoadTask = nullptr;
  struct PendingPreset;
  std::shared_ptr<PendingPreset> Pending;
  Applier Apply_;
  lumen::Preset Applied;
};

#endif
