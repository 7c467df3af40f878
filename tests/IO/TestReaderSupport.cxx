// What a reader prints is folded into the one-line error: VTK's messages, and text on stderr
// (MetaIO writes its complaints to std::cerr, 4 to 11 lines of them).
#include "lumenError.h"
#include "lumenReaderSupport.h"

#include <gtest/gtest.h>

#include <vtkImageAlgorithm.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>

#include <iostream>

namespace
{
// A source that prints like MetaIO does, and optionally reports a VTK error.
class PrintingSource : public vtkImageAlgorithm
{
public:
  static PrintingSource* New();
  vtkTypeMacro(PrintingSource, vtkImageAlgorithm)
  bool RaiseError = false;

protected:
  PrintingSource() { this->SetNumberOfInputPorts(0); }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override
  {
    std::cerr << "MetaImage: Read: cannot open slice\nMetaImage: Read: cannot open slice\n";
    if (this->RaiseError)
      vtkErrorMacro("MetaImage cannot read data from file.");
    return 1;
  }
};
vtkStandardNewMacro(PrintingSource)
}

TEST(ReaderSupport, StderrTextBecomesPartOfTheOneLineError)
{
  vtkNew<PrintingSource> quiet;
  // Without printedIsError, text alone is not an error (VTK's other readers print nothing).
  EXPECT_NO_THROW(lumen::UpdateReader("volume.mha", quiet));

  vtkNew<PrintingSource> printing;
  try
  {
    lumen::UpdateReader("volume.mha", printing, true);
    ADD_FAILURE() << "no error";
  }
  catch (const lumen::Error& e)
  {
    // Repeated lines are folded into one.
    EXPECT_STREQ(e.what(), "volume.mha: MetaImage: Read: cannot open slice");
  }

  vtkNew<PrintingSource> failing;
  failing->RaiseError = true;
  try
  {
    lumen::UpdateReader("volume.mha", failing);
    ADD_FAILURE() << "no error";
  }
  catch (const lumen::Error& e)
  {
    EXPECT_STREQ(e.what(),
      "volume.mha: MetaImage cannot read data from file. (MetaImage: Read: cannot open slice)");
  }
}
