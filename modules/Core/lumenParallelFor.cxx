#include "lumenParallelFor.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

void lumen::ParallelFor(std::size_t count, int threads,
  const std::function<void(std::size_t)>& body, const ProgressCallback& progress,
  const std::string& what)
{
  if (count == 0)
  {
    if (progress && !progress(1.0))
      throw Cancelled(what);
    return;
  }
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers =
    std::min<std::size_t>(count, threads > 0 ? static_cast<std::size_t>(threads) : hardware);

  std::atomic<std::size_t> next{ 0 };
  std::atomic<std::size_t> done{ 0 };
  std::atomic<bool> stop{ false };
  std::mutex mutex;
  std::condition_variable finished;
  std::size_t running = workers;
  std::size_t failedIndex = count;
  std::exception_ptr failure;

  auto work = [&]()
  {
    while (!stop)
    {
      const std::size_t i = next++;
      if (i >= count)
        break;
      try
      {
        body(i);
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (i < failedIndex)
        {
          failedIndex = i;
          failure = std::current_exception();
        }
        stop = true;
      }
      ++done;
    }
    std::lock_guard<std::mutex> lock(mutex);
    if (--running == 0)
      finished.notify_all();
  };

  std::vector<std::thread> pool;
  pool.reserve(workers);
  for (std::size_t t = 0; t < workers; ++t)
    pool.emplace_back(work);

  bool cancelled = false;
  {
    std::unique_lock<std::mutex> lock(mutex);
    while (running > 0)
    {
      finished.wait_for(lock, std::chrono::milliseconds(20));
      if (progress && !cancelled && running > 0)
      {
        lock.unlock();
        cancelled = !progress(static_cast<double>(done) / static_cast<double>(count));
        if (cancelled)
          stop = true;
        lock.lock();
      }
    }
  }
  for (auto& t : pool)
    t.join();
  if (failure)
    std::rethrow_exception(failure);
  if (cancelled || (progress && !progress(1.0)))
    throw Cancelled(what);
}
