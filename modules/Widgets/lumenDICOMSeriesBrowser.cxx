#include "lumenDICOMSeriesBrowser.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace
{
QString Text(const std::string& s)
{
  return QString::fromStdString(s);
}

/** DICOM's YYYYMMDD as YYYY-MM-DD; anything else as it is. */
QString StudyDate(const std::string& date)
{
  if (date.size() == 8 && date.find_first_not_of("0123456789") == std::string::npos)
    return Text(date.substr(0, 4) + "-" + date.substr(4, 2) + "-" + date.substr(6, 2));
  return Text(date);
}
}

lumenDICOMSeriesBrowser::lumenDICOMSeriesBrowser(
  const lumen::DICOMScanResult& scan, const QString& folder, QWidget* parent)
  : QDialog(parent)
  , Scan(scan)
{
  this->setWindowTitle(tr("DICOM series in %1").arg(folder));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(
    tr("%n series found; double-click one to load it.", "", static_cast<int>(scan.Series.size())),
    this));

  const QStringList headers{ tr("Patient"), tr("Patient ID"), tr("Study date"), tr("Study"),
    tr("Series #"), tr("Series"), tr("Modality"), tr("Image size"), tr("Images"), tr("Loadable") };
  this->Table = new QTableWidget(static_cast<int>(scan.Series.size()), headers.size(), this);
  this->Table->setHorizontalHeaderLabels(headers);
  this->Table->setSelectionBehavior(QAbstractItemView::SelectRows);
  this->Table->setSelectionMode(QAbstractItemView::SingleSelection);
  this->Table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  this->Table->verticalHeader()->hide();
  this->Table->horizontalHeader()->setStretchLastSection(true);
  for (int row = 0; row < static_cast<int>(scan.Series.size()); ++row)
  {
    const lumen::DICOMSeries& s = scan.Series[static_cast<std::size_t>(row)];
    const QStringList cells{ Text(s.PatientName), Text(s.PatientID), StudyDate(s.StudyDate),
      Text(s.StudyDescription), Text(s.SeriesNumber), Text(s.SeriesDescription), Text(s.Modality),
      QString("%1 × %2").arg(s.Columns).arg(s.Rows), QString::number(s.Frames.size()),
      s.Loadable ? tr("yes") : tr("no: %1").arg(Text(s.NotLoadableReason)) };
    for (int column = 0; column < cells.size(); ++column)
    {
      auto* item = new QTableWidgetItem(cells[column]);
      if (!s.Loadable)
        item->setForeground(this->palette().color(QPalette::Disabled, QPalette::Text));
      item->setToolTip(cells[column]);
      this->Table->setItem(row, column, item);
    }
  }
  this->Table->resizeColumnsToContents();
  for (int column = 0; column + 1 < headers.size(); ++column)
    this->Table->setColumnWidth(column, std::min(this->Table->columnWidth(column), 200));
  layout->addWidget(this->Table, 3);

  // Skipped files relative to the folder, which the title names.
  const QString prefix = folder.endsWith('/') ? folder : folder + '/';
  QString skipped;
  for (const auto& file : scan.Skipped)
  {
    QString name = Text(file.File);
    if (name.startsWith(prefix))
      name = name.mid(prefix.size());
    skipped += name + ": " + Text(file.Reason) + "\n";
  }
  for (const auto& note : scan.Notes)
    skipped += tr("note: %1").arg(Text(note)) + "\n";
  layout->addWidget(
    new QLabel(tr("%n file(s) skipped:", "", static_cast<int>(scan.Skipped.size())), this));
  auto* skippedList = new QPlainTextEdit(skipped.trimmed(), this);
  skippedList->setReadOnly(true);
  skippedList->setLineWrapMode(QPlainTextEdit::NoWrap);
  layout->addWidget(skippedList, 1);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
  this->LoadButton = buttons->addButton(tr("Load"), QDialogButtonBox::AcceptRole);
  layout->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(
    this->Table, &QTableWidget::itemSelectionChanged, this, &lumenDICOMSeriesBrowser::UpdateButton);
  connect(this->Table, &QTableWidget::cellDoubleClicked, this,
    [this](int row, int)
    {
      this->selectSeries(row);
      if (this->LoadButton->isEnabled())
        this->accept();
    });

  int first = -1;
  for (std::size_t i = 0; i < scan.Series.size() && first < 0; ++i)
    if (scan.Series[i].Loadable)
      first = static_cast<int>(i);
  this->selectSeries(first);
  this->UpdateButton();
  this->resize(1100, 520);
}

int lumenDICOMSeriesBrowser::selectedSeries() const
{
  const auto rows = this->Table->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.front().row();
}

void lumenDICOMSeriesBrowser::selectSeries(int index)
{
  if (index < 0 || index >= this->Table->rowCount())
    this->Table->clearSelection();
  else
    this->Table->selectRow(index);
}

void lumenDICOMSeriesBrowser::UpdateButton()
{
  const int row = this->selectedSeries();
  this->LoadButton->setEnabled(
    row >= 0 && this->Scan.Series[static_cast<std::size_t>(row)].Loadable);
}
