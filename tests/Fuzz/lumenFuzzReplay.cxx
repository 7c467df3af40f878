// Without libFuzzer (GCC builds, CI): replays every file of the given folders through the fuzz
// target linked with it, each as it is and in a fixed number of deterministic mutations
// (lumenFuzzMutations.h), so that the ctest run is short, bounded and the same every time.
//
// The inputs run in a child process (fork), one after the other, each under a wall-clock limit
// (--timeout), with an address-space limit (--memory; not under AddressSanitizer, whose shadow
// memory needs the address space), stdin from /dev/null and its output kept aside; the child
// reports each input's start and outcome through a pipe. An input that ends in a volume or parse
// result, a file skipped with a reason, or a lumen::Error is a pass. A signal, a timeout (the
// child is killed), std::bad_alloc, another exception or another exit is a finding: one line
// "FINDING <kind>: <seed> <mutation> (<what>)" and the last lines the input printed; a new child
// goes on with the next input.
//
//   lumenFuzzReplay [--seeds-only] [--mutations N] [--seed S] [--timeout SECONDS] [--memory MB]
//                   [--text] [--fields BYTES] [--dict FILE] [--known FILE] [--recheck-known]
//                   [--isolate]
//                   [--write-findings FILE] [--keep DIR] DIR...
//
// The mutations of one seed file depend on its name and --seed only (not on the other files).
// --known: findings expected on the current code, one "<seed file> <mutation>" per line (# starts
// a comment): reported as known, not failures; a listed input that passes is reported as fixed.
// A listed input whose comment starts with "timeout" is not run again (each would cost the whole
// --timeout) unless --recheck-known is given.
// --write-findings: every finding in that format. --keep: each failing input is written there.
// --isolate: a child per input (slower; for a finding that needs the inputs before it).
// The exit status is 1 when there is a finding not in --known, or no input at all.
#include "lumenFuzzMutations.h"
#include "lumenFuzzSupport.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <new>
#include <poll.h>
#include <set>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

#if defined(__SANITIZE_ADDRESS__)
#define LUMEN_REPLAY_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LUMEN_REPLAY_ASAN 1
#endif
#endif

namespace
{
namespace fs = std::filesystem;
using lumen::fuzz::Bytes;

struct Options
{
  std::size_t Mutations = 200;
  std::uint32_t Seed = 1;
  double Timeout = 5;
  long long MemoryMB = 2048;
  lumen::fuzz::MutationSettings Settings;
  std::string Known;
  bool RecheckKnown = false;
  bool Isolate = false;
  std::string WriteFindings;
  std::string Keep;
  std::vector<fs::path> Dirs;
};

enum ChildExit
{
  ExitOutcome = 64, // + lumen::fuzz::Outcome
  ExitBadAlloc = 3,
  ExitException = 4
};

[[noreturn]] void Usage(const std::string& message)
{
  std::cerr << "lumenFuzzReplay: " << message << "\n";
  std::exit(2);
}

long long Number(const std::string& option, const std::string& value)
{
  if (value.empty() || value.size() > 9 ||
    value.find_first_not_of("0123456789") != std::string::npos)
    Usage(option + " takes a number, not '" + value + "'");
  return std::stoll(value);
}

Options Parse(int argc, char* argv[])
{
  Options o;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    const auto value = [&]() -> std::string
    {
      if (a + 1 >= argc)
        Usage(arg + " needs a value");
      return argv[++a];
    };
    if (arg == "--seeds-only")
      o.Mutations = 0;
    else if (arg == "--text")
      o.Settings.Text = true;
    else if (arg == "--mutations")
      o.Mutations = static_cast<std::size_t>(Number(arg, value()));
    else if (arg == "--seed")
      o.Seed = static_cast<std::uint32_t>(Number(arg, value()));
    else if (arg == "--timeout")
      o.Timeout = static_cast<double>(Number(arg, value()));
    else if (arg == "--memory")
      o.MemoryMB = Number(arg, value());
    else if (arg == "--fields")
      o.Settings.FieldBytes = static_cast<std::size_t>(Number(arg, value()));
    else if (arg == "--dict")
    {
      const std::string path = value();
      if (!fs::is_regular_file(path))
        Usage(path + ": no such dictionary");
      o.Settings.Tokens = lumen::fuzz::ReadDictionary(path);
    }
    else if (arg == "--isolate")
      o.Isolate = true;
    else if (arg == "--recheck-known")
      o.RecheckKnown = true;
    else if (arg == "--known")
      o.Known = value();
    else if (arg == "--write-findings")
      o.WriteFindings = value();
    else if (arg == "--keep")
      o.Keep = value();
    else if (!arg.empty() && arg[0] == '-')
      Usage("unknown option " + arg);
    else
      o.Dirs.emplace_back(arg);
  }
  return o;
}

// "<seed file> <mutation>" keys from a --known file, each with its comment.
std::map<std::string, std::string> ReadKnown(const std::string& path)
{
  std::map<std::string, std::string> known;
  if (path.empty())
    return known;
  std::ifstream in(path);
  if (!in)
    Usage(path + ": cannot read the known findings");
  std::string line;
  while (std::getline(in, line))
  {
    const auto hash = line.find('#');
    std::string comment = hash == std::string::npos ? "" : line.substr(hash + 1);
    comment.erase(0, comment.find_first_not_of(' '));
    std::istringstream fields(line.substr(0, hash));
    std::string file, mutation;
    if (fields >> file >> mutation)
      known[file + " " + mutation] = comment;
  }
  return known;
}

// FNV-1a: the same value for a name on every platform (std::hash is not).
std::uint32_t NameHash(const std::string& name)
{
  std::uint32_t h = 2166136261u;
  for (const unsigned char c : name)
    h = (h ^ c) * 16777619u;
  return h;
}

struct Input
{
  std::string Key; // "<seed file> <mutation>"
  std::string What;
  Bytes Data;
};

// One message of the child: an input started (Event -1) or ended with an outcome (0..2).
struct Message
{
  std::uint32_t Index;
  std::int32_t Event;
};

void Send(int pipe, std::uint32_t index, std::int32_t event)
{
  const Message m{ index, event };
  (void)!::write(pipe, &m, sizeof(m));
}

// The child: runs inputs[first...] in order, reporting each through `pipe`; never returns.
[[noreturn]] void RunChild(const std::vector<Input>& inputs, std::size_t first, std::size_t end,
  const Options& o, int pipe, const std::string& log)
{
  const int null = ::open("/dev/null", O_RDONLY);
  const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (null >= 0)
    ::dup2(null, 0);
  if (out >= 0)
  {
    ::dup2(out, 1);
    ::dup2(out, 2);
  }
#ifndef LUMEN_REPLAY_ASAN
  if (o.MemoryMB > 0)
  {
    const rlim_t bytes = static_cast<rlim_t>(o.MemoryMB) * 1024 * 1024;
    const rlimit limit{ bytes, bytes };
    ::setrlimit(RLIMIT_AS, &limit);
  }
#else
  (void)o;
#endif
  for (std::size_t i = first; i < end; ++i)
  {
    // The log holds this input's output only.
    std::fflush(stdout);
    std::fflush(stderr);
    if (out >= 0 && ::ftruncate(1, 0) == 0)
      ::lseek(1, 0, SEEK_SET);
    Send(pipe, static_cast<std::uint32_t>(i), -1);
    lumen::fuzz::ResetOutcome();
    try
    {
      LLVMFuzzerTestOneInput(inputs[i].Data.data(), inputs[i].Data.size());
    }
    catch (const std::bad_alloc& e)
    {
      std::fprintf(stderr, "uncaught std::bad_alloc: %s\n", e.what());
      std::fflush(stderr);
      ::_exit(ExitBadAlloc);
    }
    catch (const std::exception& e)
    {
      std::fprintf(stderr, "uncaught exception: %s\n", e.what());
      std::fflush(stderr);
      ::_exit(ExitException);
    }
    catch (...)
    {
      std::fprintf(stderr, "uncaught exception of an unknown type\n");
      std::fflush(stderr);
      ::_exit(ExitException);
    }
    Send(
      pipe, static_cast<std::uint32_t>(i), static_cast<std::int32_t>(lumen::fuzz::LastOutcome()));
  }
  std::fflush(nullptr);
  ::_exit(0);
}

// What a child that stopped early died of.
std::string DeathOf(pid_t child, bool killed)
{
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR)
  {
  }
  if (killed)
    return "timeout";
  if (WIFSIGNALED(status))
    return std::string("crash (") + ::strsignal(WTERMSIG(status)) + ")";
  if (WEXITSTATUS(status) == ExitBadAlloc)
    return "oom (std::bad_alloc)";
  if (WEXITSTATUS(status) == ExitException)
    return "uncaught exception";
  return "exit " + std::to_string(WEXITSTATUS(status));
}

// Runs inputs[first, end) in one child until it ends or an input fails. Outcomes go to
// `outcomes` (-1: not run); returns the index of the failed input (with `finding` set), or
// `end` when the child got through.
std::size_t RunBatch(const std::vector<Input>& inputs, std::size_t first, std::size_t end,
  const Options& o, const std::string& log, std::vector<int>& outcomes, std::string& finding)
{
  int fds[2];
  if (::pipe(fds) != 0)
  {
    finding = std::string("pipe failed: ") + std::strerror(errno);
    return first;
  }
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0)
  {
    finding = std::string("fork failed: ") + std::strerror(errno);
    return first;
  }
  if (child == 0)
  {
    ::close(fds[0]);
    RunChild(inputs, first, end, o, fds[1], log);
  }
  ::close(fds[1]);
  std::size_t current = inputs.size(); // the input started and not ended
  bool killed = false;
  while (true)
  {
    pollfd p{ fds[0], POLLIN, 0 };
    const int ready = ::poll(&p, 1, static_cast<int>(o.Timeout * 1000));
    if (ready < 0 && errno == EINTR)
      continue;
    if (ready == 0)
    {
      // No word within the limit: the current input hangs.
      ::kill(child, SIGKILL);
      killed = true;
      break;
    }
    Message m;
    const ssize_t n = ::read(fds[0], &m, sizeof(m));
    if (n != static_cast<ssize_t>(sizeof(m)))
      break; // the child ended (or died)
    if (m.Event < 0)
      current = m.Index;
    else
    {
      outcomes[m.Index] = m.Event;
      current = inputs.size();
    }
  }
  ::close(fds[0]);
  const std::string death = DeathOf(child, killed);
  if (current == inputs.size())
  {
    if (death == "exit 0")
      return end;
    // Died between inputs: blame the next one that was to run.
    current = first;
    while (current < end && outcomes[current] >= 0)
      ++current;
    current = std::min(current, end - 1);
  }
  finding = death;
  return current;
}

// The last lines of the child's output for the failed input, indented, at most 6 of 300
// characters.
std::string Tail(const std::string& log)
{
  std::ifstream in(log, std::ios::binary);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty())
      lines.push_back(line.substr(0, 300));
  std::string tail;
  for (std::size_t i = lines.size() > 6 ? lines.size() - 6 : 0; i < lines.size(); ++i)
    tail += "    " + lines[i] + "\n";
  return tail;
}

// Every seed of the folders, as it is and in its mutations, in a fixed order.
std::vector<Input> MakeInputs(const Options& o)
{
  std::vector<Input> inputs;
  for (const auto& dir : o.Dirs)
  {
    std::error_code error;
    if (!fs::is_directory(dir, error))
      Usage(dir.string() + ": no such folder");
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file())
        files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& path : files)
    {
      std::ifstream in(path, std::ios::binary);
      const Bytes seed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      const std::string name = path.filename().string();
      std::mt19937 random(NameHash(name) ^ o.Seed);
      for (std::size_t m = 0; m <= o.Mutations; ++m)
      {
        Input input{ name + " " + std::to_string(m), "unmutated", {} };
        input.Data = m == 0 ? seed : lumen::fuzz::Mutate(seed, o.Settings, random, input.What);
        inputs.push_back(std::move(input));
      }
    }
  }
  return inputs;
}
}

int main(int argc, char* argv[])
{
  const Options o = Parse(argc, argv);
  const std::map<std::string, std::string> known = ReadKnown(o.Known);
  const std::vector<Input> inputs = MakeInputs(o);
  // Known timeouts are not run again unless asked (each would cost the whole --timeout).
  std::vector<bool> skip(inputs.size(), false);
  long long notRerun = 0;
  for (std::size_t i = 0; i < inputs.size(); ++i)
  {
    const auto listed = known.find(inputs[i].Key);
    skip[i] = !o.RecheckKnown && listed != known.end() && listed->second.rfind("timeout", 0) == 0;
    notRerun += skip[i];
  }
  // The children share one input folder (one runs at a time), removed at the end.
  std::error_code error;
  const fs::path base =
    fs::is_directory("/dev/shm", error) ? fs::path("/dev/shm") : fs::temp_directory_path();
  const fs::path work = base / ("lumen-fuzz-replay-" + std::to_string(::getpid()));
  fs::create_directories(work / "inputs");
  lumen::fuzz::SetInputDirectory((work / "inputs").string());
  const std::string log = (work / "child.log").string();
  if (!o.Keep.empty())
    fs::create_directories(o.Keep);
  std::ofstream findingsOut;
  if (!o.WriteFindings.empty())
    findingsOut.open(o.WriteFindings);
  std::vector<int> outcomes(inputs.size(), -1);
  std::set<std::string> failed;
  long long newFindings = 0, knownFindings = 0;
  const auto started = std::chrono::steady_clock::now();
  // A child runs up to the next skipped input (so that which inputs share a child, and the
  // state they leave, does not depend on --recheck-known), or one input with --isolate.
  for (std::size_t next = 0; next < inputs.size();)
  {
    if (skip[next])
    {
      ++next;
      continue;
    }
    std::size_t end = next;
    while (end < inputs.size() && !skip[end] && (!o.Isolate || end == next))
      ++end;
    std::string finding;
    const std::size_t at = RunBatch(inputs, next, end, o, log, outcomes, finding);
    if (at >= end)
    {
      next = end;
      continue;
    }
    // A failure the input does not show alone (the child's heap or state, left by the inputs
    // before it, is part of the cause) is still reported where it happened, and marked.
    // Such a finding is known when an input before it in the child is a known finding (the likely
    // cause, such as a heap overrun that a later allocation trips over), which is then not fixed.
    bool carried = false;
    if (!o.Isolate && at > next && finding != "timeout")
    {
      std::vector<int> alone(inputs.size(), -1);
      std::string again;
      if (RunBatch(inputs, at, at + 1, o, log + ".alone", alone, again) > at)
      {
        finding += ", not alone: after the inputs before it in its child";
        for (std::size_t i = next; i < at; ++i)
          if (known.count(inputs[i].Key))
          {
            carried = true;
            failed.insert(inputs[i].Key);
          }
      }
    }
    const Input& input = inputs[at];
    failed.insert(input.Key);
    const bool isKnown = carried || known.count(input.Key) > 0;
    (isKnown ? knownFindings : newFindings) += 1;
    // A new finding shows the input's last lines of output; a known one its line only.
    std::cout << (isKnown ? "known finding " : "FINDING ") << finding << ": " << input.Key << " ("
              << input.What << ")\n"
              << (isKnown ? "" : Tail(log)) << std::flush;
    if (findingsOut.is_open())
      findingsOut << input.Key << "  # " << finding << ": " << input.What << "\n";
    if (!o.Keep.empty())
    {
      std::string name = finding.substr(0, finding.find(' ')) + "-" + input.Key;
      std::replace(name.begin(), name.end(), ' ', '-');
      std::ofstream(fs::path(o.Keep) / name, std::ios::binary)
        .write(reinterpret_cast<const char*>(input.Data.data()),
          static_cast<std::streamsize>(input.Data.size()));
    }
    next = at + 1;
  }
  long long counts[3] = { 0, 0, 0 }, run = 0;
  for (std::size_t i = 0; i < inputs.size(); ++i)
  {
    if (skip[i])
      failed.insert(inputs[i].Key);
    else
      ++run;
    if (outcomes[i] >= 0)
      ++counts[outcomes[i]];
  }
  long long fixed = 0;
  for (const auto& entry : known)
    if (!failed.count(entry.first))
    {
      ++fixed;
      std::cout << "fixed: " << entry.first << " no longer fails; remove it from " << o.Known
                << "\n";
    }
  fs::remove_all(work, error);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::cout << "replayed " << run << " inputs in " << static_cast<int>(seconds + 0.5)
            << " s: " << counts[0] << " accepted, " << counts[1] << " refused (lumen::Error), "
            << counts[2] << " skipped with a reason; " << newFindings << " new findings, "
            << knownFindings << " known, " << fixed << " known no longer failing, " << notRerun
            << " known timeouts not run again (--recheck-known runs them)\n";
  return newFindings == 0 && run > 0 ? 0 : 1;
}
