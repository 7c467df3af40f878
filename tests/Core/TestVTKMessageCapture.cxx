// VTK's messages folded into one line: an algorithm that fails without a message of its own
// used to come out as "FORWARD_DIRECTION: 0", the last line of the request VTK prints.
#include "lumenError.h"
#include "lumenVTKMessageCapture.h"

#include <gtest/gtest.h>

#include <vtkImageAlgorithm.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>

namespace
{
class FailingImageSource : public vtkImageAlgorithm
{
public:
  static FailingImageSource* New();
  vtkTypeMacro(FailingImageSource, vtkImageAlgorithm)

protected:
  FailingImageSource() { this->SetNumberOfInputPorts(0); }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override
  {
    return 0;
  }
};
vtkStandardNewMacro(FailingImageSource)
}

TEST(VTKMessageCapture, AFailedAlgorithmIsNamed)
{
  lumen::VTKMessageCapture capture;
  vtkNew<FailingImageSource> source;
  source->Update();
  ASSERT_TRUE(capture.HasError());
  EXPECT_EQ(
    capture.FirstError(), "FailingImageSource failed (it returned failure without a message)");
  try
  {
    capture.ThrowIfError("in.vti");
    ADD_FAILURE();
  }
  catch (const lumen::Error& e)
  {
    EXPECT_EQ(std::string(e.what()).find("FORWARD_DIRECTION"), std::string::npos) << e.what();
  }
}
