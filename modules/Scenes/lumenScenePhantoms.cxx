#include "lumenScenePhantoms.h"

#include <map>
#include <memory>
#include <mutex>

lumen::PhantomParameters lumen::scenes::PhantomParametersOfSize(
  const std::array<int, 3>& dimensions, std::uint64_t seed)
{
  PhantomParameters p;
  p.Dimensions = dimensions;
  p.Seed = seed;
  return p;
}

const lumen::Phantom& lumen::scenes::SharedPhantom(const std::array<int, 3>& dimensions)
{
  static std::mutex mutex;
  static std::map<std::array<int, 3>, std::unique_ptr<const Phantom>> phantoms;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& phantom = phantoms[dimensions];
  if (!phantom)
  {
    phantom = std::make_unique<const Phantom>(MakePhantom(PhantomParametersOfSize(dimensions)));
  }
  return *phantom;
}
