// `traitbench synth`: a preset's or a crop file's synthetic dataset with
// exact truth (harness/synth.hpp).
#include <fmt/format.h>

#include "core/error.hpp"
#include "harness/commands/commands.hpp"
#include "synthetic/crop_file.hpp"
#include "synthetic/presets.hpp"

namespace tb {

int synth_command(const SynthArgs& a) {
  SynthOptions so = a.options;
  if (so.preset.empty() == a.crop.empty())
    fail_usage("synth: give exactly one of --preset NAME (traitbench list presets) and --crop FILE");
  // The whole file is checked here, before any sample is drawn.
  if (!a.crop.empty()) so.crop = load_crop_file(a.crop);
  so.seed = parse_seed(a.seed, "--seed");
  so.out = a.out;
  so.extra_noise_sd = a.noise_mm * 1e-3;
  so.ideal_density = a.density_per_mm2 * 1e6;
  if (!a.sensor.empty()) so.sensor = parse_sensor(a.sensor);
  so.plant_cloud = parse_plant_cloud(a.plant_cloud);
  Progress progress("synth", progress_mode(a.execution));
  so.progress = &progress;
  const auto r = synthesize(so);
  fmt::print("{}: {} samples, {} plant rows, {} leaf rows ({} leaves seen by fewer than {} points left out), "
             "{} points, {:.1f} s\nwrote {}/manifest.csv\n",
             so.crop ? a.crop : so.preset, r.samples, r.plant_rows, r.leaf_rows, r.leaves_unseen, so.min_leaf_points, r.points,
             r.seconds, a.out);
  if (r.plant_rows > 0 && (r.leaves_turned > 0 || r.leaves_crossing > 0)) {
    const bool separating = so.crop ? so.crop->separate_leaves : find_preset(so.preset).separate_leaves;
    fmt::print("{} leaves turned about the stem so as not to cross an earlier leaf; {} leaves cross an earlier "
               "leaf{}\n",
               r.leaves_turned, r.leaves_crossing,
               separating ? " at every azimuth tried" : " (plant.separate_leaves off: leaves stand as drawn)");
  }
  return 0;
}

}  // namespace tb
