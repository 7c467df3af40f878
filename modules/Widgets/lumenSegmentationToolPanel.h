#ifndef lumenSegmentationToolPanel_h
#define lumenSegmentationToolPanel_h

#include "lumenLabelEditModel.h"
#include "lumenSegmentationTool.h"

#include <QWidget>

#include <cstdint>
#include <map>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class lumenBackgroundTask;

/**
 * The segmentation tools: one of lumen::SegmentationOperations() with its parameters, the
 * segment the result goes into and how (replace, add, remove), the source segment of the label
 * operations, and the seeds (ctrl + click in a slice view adds one for the target segment;
 * Clear seeds). Run takes the tool's input from the model (lumen::MakeToolInput), runs
 * lumen::RunSegmentationTool on a worker thread (lumenBackgroundTask) with a progress bar and
 * Cancel, and applies the result on the GUI thread (lumen::ApplyToolResult): one undo step.
 * Only the rows the chosen operation reads are shown.
 */
class lumenSegmentationToolPanel : public QWidget
{
  Q_OBJECT

public:
  explicit lumenSegmentationToolPanel(lumen::LabelEditModel& model, QWidget* parent = nullptr);
  ~lumenSegmentationToolPanel() override;

  /** The parameters the controls hold now. */
  lumen::SegmentationToolParameters parameters() const;
  /** Puts these parameters into the controls (the operation included). */
  void setParameters(const lumen::SegmentationToolParameters& parameters);
  std::uint16_t targetSegment() const;
  void setTargetSegment(std::uint16_t id);
  std::uint16_t sourceSegment() const;
  void setSourceSegment(std::uint16_t id);
  lumen::ApplyMode mode() const;
  void setMode(lumen::ApplyMode mode);

  /** Adds a seed for the target segment at this world point (ctrl + click in a view). */
  void addSeed(double x, double y, double z);

  /** Starts the tool (as the Run button); false with toolFinished's error when it cannot. */
  bool run();
  void cancel();
  bool isRunning() const;

signals:
  /** A run ended: applied (with its summary), cancelled or failed (with the error). */
  void toolFinished(bool ok, const QString& message);

private:
  void Refresh(unsigned changes);
  void ShowRows();
  void Finished(bool ok, bool cancelled, const QString& error);
  void SetRunning(bool running);

  lumen::LabelEditModel& Model;
  int Observer = 0;
  lumenBackgroundTask* Task = nullptr;
  QComboBox* Operation = nullptr;
  QComboBox* Target = nullptr;
  QComboBox* Mode = nullptr;
  QComboBox* Source = nullptr;
  QFormLayout* Form = nullptr;
  QDoubleSpinBox* Lower = nullptr;
  QDoubleSpinBox* Upper = nullptr;
  QDoubleSpinBox* Center = nullptr;
  QDoubleSpinBox* Width = nullptr;
  QCheckBox* Confidence = nullptr;
  QDoubleSpinBox* Multiplier = nullptr;
  QSpinBox* Iterations = nullptr;
  QComboBox* Connectivity = nullptr;
  QLineEdit* Scales = nullptr;
  QDoubleSpinBox* C = nullptr;
  QDoubleSpinBox* Response = nullptr;
  QDoubleSpinBox* Radius = nullptr;
  QComboBox* Shape = nullptr;
  QSpinBox* Count = nullptr;
  QDoubleSpinBox* MinimumVolume = nullptr;
  QDoubleSpinBox* GradientScale = nullptr;
  QLabel* SeedCount = nullptr;
  QPushButton* ClearSeeds = nullptr;
  QPushButton* RunButton = nullptr;
  QPushButton* CancelButton = nullptr;
  QProgressBar* Progress = nullptr;
  QLabel* Status = nullptr;
  // The run in flight: what it was started with.
  lumen::SegmentationToolParameters Running;
  std::uint16_t RunningTarget = 0;
  std::uint16_t RunningSource = 0;
  lumen::ApplyMode RunningMode = lumen::ApplyMode::Replace;
  vtkSmartPointer<vtkImageData> RunningImage;
  std::shared_ptr<lumen::SegmentationToolResult> Result;
};

#endif
