// The reference truth (reference_truth.hpp): an exact value through the
// model of the paper's measuring instrument, deterministically.
#include "harness/reference_truth.hpp"

#include <cmath>
#include <fmt/format.h>
#include <set>
#include <utility>

#include "core/csv.hpp"
#include "core/format.hpp"
#include "core/random.hpp"

namespace tb {

double reference_value(const InstrumentModel& m, double exact, std::uint64_t seed, std::string_view sample_id,
                       Trait trait, double scale) {
  // The draws depend on (seed, sample, trait) only; both are made whether
  // or not their sd is 0, so that one model's draw does not depend on the
  // other's settings.
  Rng rng(derive_seed(seed ^ 0x7265666572656e63ull /* "referenc" */, sample_id, trait_id(trait)));
  const double z1 = rng.normal();
  const double z2 = rng.normal();
  const double k = scale;
  double v = exact * (1.0 + k * m.relative_bias + k * m.relative_sd * z2) + k * m.bias + k * m.sd * z1;
  if (const double step = k * m.resolution; step > 0.0) v = std::round(v / step) * step;
  return v;
}

RunResult with_reference_truth(const RunResult& run, const ReferenceProtocol& protocol, std::uint64_t seed,
                               double scale) {
  RunResult out = run;
  for (auto& r : out.rows) {
    if (!r.truth) continue;
    const auto it = protocol.find(r.trait);
    if (it == protocol.end()) continue;
    r.truth = reference_value(it->second, *r.truth, seed, r.sample_id, r.trait, scale);
  }
  return out;
}

std::string reference_truth_csv(const RunResult& run, const ReferenceProtocol& protocol, std::uint64_t seed) {
  std::string csv = "sample,trait,exact,reference,instrument\n";
  std::set<std::pair<std::string, Trait>> seen;
  for (const auto& r : run.rows) {
    if (!r.truth) continue;
    const auto it = protocol.find(r.trait);
    if (it == protocol.end() || !seen.insert({r.sample_id, r.trait}).second) continue;
    csv += fmt::format("{},{},{},{},{}\n", csv_field(r.sample_id), trait_id(r.trait), format_shortest(*r.truth),
                       format_shortest(reference_value(it->second, *r.truth, seed, r.sample_id, r.trait)),
                       csv_field(it->second.instrument));
  }
  return csv;
}

}  // namespace tb
