#ifndef lumenScenePhantoms_h
#define lumenScenePhantoms_h

// The CT-angiography phantom (lumen::MakePhantom, Core) at the sizes the tests and the benchmark
// render, generated once per process and shared.

#include "lumenPhantom.h"

#include <array>
#include <cstdint>

namespace lumen
{
namespace scenes
{
/** The full phantom: 256 × 256 × 200 voxels (PhantomParameters' default). */
constexpr std::array<int, 3> DefaultPhantomSize{ { 256, 256, 200 } };
/** Half the voxels per axis (1.4 × 1.4 × 2.5 mm): the label baselines. */
constexpr std::array<int, 3> HalfPhantomSize{ { 128, 128, 100 } };
/** A quarter per axis (2.8 × 2.8 × 5 mm): fast renders of the whole anatomy. */
constexpr std::array<int, 3> SmallPhantomSize{ { 64, 64, 50 } };

/**
 * The default phantom's parameters with `dimensions` voxels over the same extent (so coarser
 * voxels) and the noise seed `seed`.
 */
PhantomParameters PhantomParametersOfSize(
  const std::array<int, 3>& dimensions, std::uint64_t seed = PhantomParameters().Seed);

/**
 * MakePhantom(PhantomParametersOfSize(dimensions)), generated on the first call for those
 * dimensions and kept for the life of the process (thread-safe). Its volumes must not be
 * modified: every caller shares them.
 */
const Phantom& SharedPhantom(const std::array<int, 3>& dimensions = DefaultPhantomSize);
}
}

#endif
