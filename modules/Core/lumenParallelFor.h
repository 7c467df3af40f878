#ifndef lumenParallelFor_h
#define lumenParallelFor_h

#include "lumenCancelled.h"

#include <cstddef>
#include <functional>
#include <string>

namespace lumen
{
/**
 * Runs body(i) for i in [0, count) on `threads` worker threads (0: one per hardware thread),
 * handing out indices one at a time, while the calling thread reports progress (the fraction of
 * indices done) every 20 ms and at the end. When progress returns false the workers stop taking
 * indices and Cancelled(what) is thrown. When a body throws, the workers stop and the exception
 * of the lowest index that threw is rethrown, so that the error reported does not depend on
 * scheduling.
 */
void ParallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& body,
  const ProgressCallback& progress, const std::string& what);
}

#endif
