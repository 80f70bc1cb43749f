// `traitbench render`: a picture of a preset's sample, its true model beside
// its simulated scan (harness/render.hpp).
#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "harness/commands/commands.hpp"
#include "harness/render.hpp"
#include "synthetic/crop_file.hpp"

namespace tb {

int render_command(const RenderArgs& a) {
  SampleOptions opts;
  if (!a.sensor.empty()) opts.sensor = parse_sensor(a.sensor);
  const auto sample = make_sample(resolve_crop(a.preset), a.sample - 1, parse_seed(a.seed, "--seed"), opts);
  write_file_atomic(a.out, render_sample_png(sample));
  fmt::print("wrote {} ({}, {} points)\n", a.out, sample.id, sample.scan.size());
  return 0;
}

}  // namespace tb
