// Synthetic lettuce-kinect scans the stage, height and pipeline tests share
// (made once per process: a scan costs 2-4 s).
#pragma once

#include "synthetic/presets.hpp"

namespace tb::test {

// Sample `index` of the lettuce-kinect preset, seed 1, cached.
const SyntheticSample& lettuce_scan(int index);

}  // namespace tb::test
