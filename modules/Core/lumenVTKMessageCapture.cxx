#include "lumenVTKMessageCapture.h"

#include "lumenError.h"

#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <sstream>
#include <vector>

namespace
{
// VTK messages look like "ERROR: In file.cxx, line 12\nvtkClass (0x55d): the message\n\n".
std::string Simplify(const char* text)
{
  std::string message = text ? text : "";
  // The executive's "Algorithm vtkX(0x...) returned failure for request: vtkInformation ..."
  // prints the whole request after it; its last line ("FORWARD_DIRECTION: 0") says nothing.
  const auto failure = message.find(") returned failure for request");
  const auto algorithm = message.rfind("Algorithm ", failure);
  if (failure != std::string::npos && algorithm != std::string::npos)
  {
    const std::string name = message.substr(algorithm + 10, failure - algorithm - 10);
    return name.substr(0, name.find('(')) + " failed (it returned failure without a message)";
  }
  std::istringstream lines(message);
  std::string line;
  std::string last;
  while (std::getline(lines, line))
  {
    if (!line.empty() && line.rfind("ERROR: In ", 0) != 0 && line.rfind("Warning: In ", 0) != 0 &&
      line.rfind("Generic Warning: In ", 0) != 0)
    {
      last = line;
    }
  }
  const auto pos = last.find("): ");
  if (pos != std::string::npos && last.find(" (0x") != std::string::npos)
  {
    last = last.substr(pos + 3);
  }
  while (!last.empty() && (last.back() == ' ' || last.back() == '\r'))
  {
    last.pop_back();
  }
  return last;
}

class CapturingOutputWindow : public vtkOutputWindow
{
public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow)

  void DisplayErrorText(const char* text) override { this->Errors.push_back(Simplify(text)); }
  void DisplayWarningText(const char* text) override { this->Warnings.push_back(Simplify(text)); }
  void DisplayGenericWarningText(const char* text) override
  {
    this->Warnings.push_back(Simplify(text));
  }
  void DisplayText(const char*) override {}
  void DisplayDebugText(const char*) override {}

  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

protected:
  CapturingOutputWindow() = default;
  ~CapturingOutputWindow() override = default;
};
vtkStandardNewMacro(CapturingOutputWindow)
}

struct lumen::VTKMessageCapture::Internals
{
  vtkSmartPointer<vtkOutputWindow> Previous;
  vtkSmartPointer<CapturingOutputWindow> Window;
};

lumen::VTKMessageCapture::VTKMessageCapture()
  : Impl(new Internals)
{
  this->Impl->Previous = vtkOutputWindow::GetInstance();
  this->Impl->Window = vtkSmartPointer<CapturingOutputWindow>::New();
  vtkOutputWindow::SetInstance(this->Impl->Window);
}

lumen::VTKMessageCapture::~VTKMessageCapture()
{
  vtkOutputWindow::SetInstance(this->Impl->Previous);
}

bool lumen::VTKMessageCapture::HasError() const
{
  return !this->Impl->Window->Errors.empty();
}

std::string lumen::VTKMessageCapture::FirstError() const
{
  return this->HasError() ? this->Impl->Window->Errors.front() : std::string();
}

std::string lumen::VTKMessageCapture::Warnings() const
{
  std::string all;
  for (const auto& w : this->Impl->Window->Warnings)
  {
    all += (all.empty() ? "" : "; ") + w;
  }
  return all;
}

void lumen::VTKMessageCapture::Clear()
{
  this->Impl->Window->Errors.clear();
  this->Impl->Window->Warnings.clear();
}

void lumen::VTKMessageCapture::ThrowIfError(const std::string& context) const
{
  if (this->HasError())
  {
    throw lumen::Error(context + ": " + this->FirstError());
  }
}
