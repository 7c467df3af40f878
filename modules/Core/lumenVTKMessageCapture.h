#ifndef lumenVTKMessageCapture_h
#define lumenVTKMessageCapture_h

#include <memory>
#include <string>

namespace lumen
{
/**
 * Captures what VTK prints through vtkOutputWindow while the object lives.
 *
 * VTK reports failures (a reader that cannot open a file, a mapper that cannot render a blend
 * mode) as printed text rather than as return values. Lumen turns the first error into a
 * lumen::Error instead of letting multi-line VTK text reach the user. Not thread safe: install it
 * from the thread that drives the pipeline. Nested captures restore the previous window.
 */
class VTKMessageCapture
{
public:
  VTKMessageCapture();
  ~VTKMessageCapture();
  VTKMessageCapture(const VTKMessageCapture&) = delete;
  VTKMessageCapture& operator=(const VTKMessageCapture&) = delete;

  /** True when VTK reported at least one error. */
  bool HasError() const;
  /** The first error, reduced to its last line without VTK's file/line prefix. */
  std::string FirstError() const;
  /** All warnings, one per entry, reduced the same way. */
  std::string Warnings() const;
  /** Forget what was captured so far. */
  void Clear();

  /** Throws lumen::Error("<context>: <first error>") when an error was captured. */
  void ThrowIfError(const std::string& context) const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};
}

#endif
