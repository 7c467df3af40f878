// The series browser of File > Open DICOM on a scan of synthetic series (one loadable, one not)
// and skipped files; offscreen Qt. The dialog is also saved as a PNG in the test's folder, to
// look at.
#include "lumenDICOMScanner.h"
#include "lumenDICOMSeriesBrowser.h"
#include "lumenQtTestApplication.h"
#include "lumenSyntheticDICOM.h"
#include "lumenTestSupport.h"

#include <QApplication>
#include <QDialogButtonBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTableWidget>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace
{
std::string Folder()
{
  const std::string dir =
    std::string(LUMEN_TEST_OUTPUT_DIR) + "/widgets/" + lumen::test::CurrentTestName();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

QApplication& App()
{
  return lumen::test::QtApplication();
}
}

TEST(DICOMSeriesBrowser, ListsSeriesAndSkippedFiles)
{
  App();
  const std::string dir = Folder();
  lumen::test::SyntheticSeries ct;
  ct.Directory = dir;
  ct.Prefix = "ct";
  lumen::test::WriteSyntheticSeries(ct);
  lumen::test::SyntheticSeries odd;
  odd.Directory = dir;
  odd.Prefix = "odd";
  // Not loadable: its files say YBR_FULL_422 (patched in place, same length) where GDCM wrote
  // MONOCHROME2.
  for (const std::string& file : lumen::test::WriteSyntheticSeries(odd))
  {
    std::string bytes(std::filesystem::file_size(file), '\0');
    std::ifstream(file, std::ios::binary)
      .read(&bytes[0], static_cast<std::streamsize>(bytes.size()));
    const auto at = bytes.find("MONOCHROME2 ");
    ASSERT_NE(at, std::string::npos);
    std::fstream io(file, std::ios::in | std::ios::out | std::ios::binary);
    io.seekp(static_cast<std::streamoff>(at));
    io.write("YBR_FULL_422", 12);
  }
  std::ofstream(dir + "/notes.txt") << "not DICOM";
  lumen::test::WriteStructuredReport(dir + "/report.dcm");

  const lumen::DICOMScanResult scan = lumen::ScanDICOM(dir);
  ASSERT_EQ(scan.Series.size(), 2u);
  lumenDICOMSeriesBrowser browser(scan, QString::fromStdString(dir));
  auto* table = browser.findChild<QTableWidget*>();
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(table->rowCount(), 2);
  ASSERT_EQ(table->columnCount(), 10);
  EXPECT_EQ(table->horizontalHeaderItem(9)->text(), "Loadable");
  int loadable = -1, refused = -1;
  for (int row = 0; row < 2; ++row)
  {
    const auto& s = scan.Series[static_cast<std::size_t>(row)];
    (s.Loadable ? loadable : refused) = row;
    EXPECT_EQ(table->item(row, 0)->text().toStdString(), s.PatientName);
    EXPECT_EQ(table->item(row, 1)->text().toStdString(), s.PatientID);
    EXPECT_EQ(table->item(row, 5)->text().toStdString(), s.SeriesDescription);
    EXPECT_EQ(table->item(row, 6)->text().toStdString(), "CT");
    EXPECT_EQ(table->item(row, 7)->text(), QString::fromUtf8("7 × 5"));
    EXPECT_EQ(table->item(row, 8)->text(), "3");
  }
  ASSERT_GE(loadable, 0);
  ASSERT_GE(refused, 0);
  EXPECT_EQ(table->item(loadable, 9)->text(), "yes");
  EXPECT_TRUE(table->item(refused, 9)->text().startsWith("no: "));
  EXPECT_TRUE(table->item(refused, 9)->text().contains("colour image"));

  const auto* skipped = browser.findChild<QPlainTextEdit*>();
  ASSERT_NE(skipped, nullptr);
  EXPECT_TRUE(skipped->toPlainText().contains("\nreport.dcm: not an image") ||
    skipped->toPlainText().startsWith("report.dcm: not an image"));
  EXPECT_TRUE(skipped->toPlainText().contains("notes.txt: not a DICOM file"));

  // The loadable series is selected first; a refused one cannot be loaded.
  QPushButton* load = nullptr;
  for (QPushButton* b : browser.findChildren<QPushButton*>())
    if (b->text() == "Load")
      load = b;
  ASSERT_NE(load, nullptr);
  EXPECT_EQ(browser.selectedSeries(), loadable);
  EXPECT_TRUE(load->isEnabled());
  browser.selectSeries(refused);
  EXPECT_EQ(browser.selectedSeries(), refused);
  EXPECT_FALSE(load->isEnabled());
  // Double-click on the refused row does not accept; on the loadable one it does.
  emit table->cellDoubleClicked(refused, 0);
  EXPECT_EQ(browser.result(), QDialog::Rejected);
  browser.selectSeries(loadable);
  browser.show();
  App().processEvents();
  EXPECT_TRUE(browser.grab().save(QString::fromStdString(dir + "/browser.png")));
  emit table->cellDoubleClicked(loadable, 3);
  EXPECT_EQ(browser.result(), QDialog::Accepted);
  EXPECT_EQ(browser.selectedSeries(), loadable);
}
