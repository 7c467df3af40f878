#ifndef lumenDICOMSeriesBrowser_h
#define lumenDICOMSeriesBrowser_h

#include "lumenDICOMSeries.h"

#include <QDialog>

class QTableWidget;
class QPushButton;

/**
 * The series browser of File ▸ Open DICOM…: one row per series that lumen::ScanDICOM() found
 * (patient name and ID, study date and description, series number and description, modality,
 * image size, number of images, and "yes" or why it does not load as a volume), and below it the
 * skipped files, each with its reason, and the scan's notes.
 *
 * Double-click on a loadable series, or select it and press Load, to accept; selectedSeries()
 * then tells which. Series that do not load cannot be accepted (Load is disabled for them). The
 * first loadable series is selected initially.
 */
class lumenDICOMSeriesBrowser : public QDialog
{
  Q_OBJECT

public:
  lumenDICOMSeriesBrowser(
    const lumen::DICOMScanResult& scan, const QString& folder, QWidget* parent = nullptr);

  /** The index into scan.Series of the chosen series; -1 when none is selected. */
  int selectedSeries() const;

  /** Selects a row (for scripts and tests); -1 clears the selection. */
  void selectSeries(int index);

private:
  void UpdateButton();

  const lumen::DICOMScanResult& Scan;
  QTableWidget* Table = nullptr;
  QPushButton* LoadButton = nullptr;
};

#endif
