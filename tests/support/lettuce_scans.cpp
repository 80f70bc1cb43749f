#include "support/lettuce_scans.hpp"

#include <map>
#include <mutex>

namespace tb::test {
const SyntheticSample& lettuce_scan(int index) {
  static std::map<int, SyntheticSample> cache;
  static std::mutex lock;
  const std::lock_guard<std::mutex> guard(lock);
  auto it = cache.find(index);
  if (it == cache.end()) it = cache.emplace(index, make_sample(find_preset("lettuce-kinect"), index, 1)).first;
  return it->second;
}
}  // namespace tb::test
