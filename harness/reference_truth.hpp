// Reference truth (issue 17, point 3): the exact synthetic value passed
// through a documented model of the paper's own measuring instrument and
// protocol (a ruler's graduation and reading error, an inclinometer's error,
// an image-based leaf-area measurement's relative error), so that our
// figures are scored like-for-like with the paper's, whose reference was a
// person with an instrument, not the exact value.
//
// The model of one trait's instrument, applied to an exact value x at a
// scale k (1: the protocol as documented; 0: the exact value):
//   reading = x (1 + k relative_bias + k relative_sd z2) + k bias + k sd z1
//   reference = reading rounded to the nearest multiple of k resolution
//               (no rounding when k resolution is 0)
// z1, z2 standard normal, drawn from a seed derived from the experiment's
// seed, the sample id and the trait id only: the same inputs give the same
// reference value, whatever the run order, --jobs or the method (a person
// measured each leaf or plant once; every method is scored against that
// one reading). At every scale the same z1, z2 are used, so a sweep over k
// moves the reference smoothly.
//
// Values are SI (degrees for angles), as everywhere inside the harness.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "core/traits.hpp"
#include "harness/result_rows.hpp"

namespace tb {

struct InstrumentModel {
  std::string instrument;     // what the paper names ("ruler, by hand"), or ours
  double resolution = 0.0;    // SI: the reading is rounded to this graduation; 0: not rounded
  double sd = 0.0;            // SI: sd of the reading error
  double relative_sd = 0.0;   // fraction of the value: sd of a relative error (meters, image scales)
  double bias = 0.0;          // SI: a systematic offset
  double relative_bias = 0.0; // fraction: a systematic scale error
  std::string source;         // where each number comes from (the paper's section, a datasheet, "ours")
};

// Per trait, the instrument model of the paper's protocol.
using ReferenceProtocol = std::map<Trait, InstrumentModel>;

// The reference value of `exact` (see above). `scale` >= 0.
[[nodiscard]] double reference_value(const InstrumentModel& model, double exact, std::uint64_t seed,
                                     std::string_view sample_id, Trait trait, double scale = 1.0);

// `run` with each row's truth replaced by its reference value, for the
// rows whose trait the protocol lists (the others keep the exact truth).
[[nodiscard]] RunResult with_reference_truth(const RunResult& run, const ReferenceProtocol& protocol,
                                             std::uint64_t seed, double scale = 1.0);

// reference_truth.csv: sample,trait,exact,reference,instrument, one row per
// (sample, trait) of the protocol's traits that the run holds a truth for,
// in the run's row order; values SI (degrees for angles).
[[nodiscard]] std::string reference_truth_csv(const RunResult& run, const ReferenceProtocol& protocol,
                                              std::uint64_t seed);

}  // namespace tb
