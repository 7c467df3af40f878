#ifndef lumenFuzzSupport_h
#define lumenFuzzSupport_h

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace lumen
{
namespace fuzz
{
/**
 * How one input ended. A crash, a sanitizer report, an uncaught exception, a timeout or running
 * out of memory are findings and never reach Record().
 */
enum class Outcome
{
  Accepted = 0, ///< read or parsed
  Refused = 1,  ///< a lumen::Error: a clean refusal, which is a pass
  Skipped = 2   ///< DICOM: the file was skipped with a reason
};

/** Notes the outcome of the current input (the replay driver reports it). */
void Record(Outcome outcome);

/** The outcome of the last input, Refused when none was recorded since ResetOutcome(). */
Outcome LastOutcome();
void ResetOutcome();

/**
 * Runs `work` on the current input: records Accepted when it returns, Refused when it throws
 * lumen::Error. Any other exception propagates (a finding).
 */
void Guarded(const std::function<void()>& work);

/**
 * The folder the targets write their inputs into: the one SetInputDirectory() named, else
 * lumen-fuzz-<pid> under /dev/shm (or the temporary folder where /dev/shm is absent), created on
 * first use and removed when the process exits normally.
 */
std::string InputDirectory();
void SetInputDirectory(const std::string& directory);

/** Writes the bytes to InputDirectory()/name and returns the path. */
std::string WriteInput(const std::uint8_t* data, std::size_t size, const std::string& name);

/** The same bytes gzip-compressed (for the .nii.gz form of a NIfTI input). */
std::string WriteGzipInput(const std::uint8_t* data, std::size_t size, const std::string& name);

/** Removes the file WriteInput() wrote (errors ignored). */
void RemoveInput(const std::string& path);

/**
 * Once per process: turns Lumen's descriptor-level stderr capture off (LUMEN_STDERR_CAPTURE=0),
 * since AddressSanitizer's reports end the process and must reach stderr directly.
 */
void Initialize();
}
}

#endif
