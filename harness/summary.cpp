#include "harness/summary.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "core/error.hpp"
#include "core/random.hpp"

namespace tb {

std::vector<SummaryRow> summarize(const RunResult& run, const BootstrapOptions& bootstrap, bool by_group) {
  // Keys in first-seen order of the rows, which follow the run's method and
  // trait order.
  using Key = std::tuple<std::string, Trait, std::string>;
  std::vector<Key> order;
  std::map<Key, std::vector<const ResultRow*>> groups;
  for (const auto& r : run.rows) {
    Key k{r.method, r.trait, by_group ? r.group : std::string()};
    auto [it, fresh] = groups.try_emplace(k);
    if (fresh) order.push_back(k);
    it->second.push_back(&r);
  }
  if (by_group) {
    // Group order: method, trait, then group name.
    std::stable_sort(order.begin(), order.end(), [&](const Key& a, const Key& b) {
      const auto pos = [&](const std::string& m) {
        return std::find(run.methods.begin(), run.methods.end(), m) - run.methods.begin();
      };
      return std::tuple(pos(std::get<0>(a)), std::get<1>(a), std::get<2>(a)) <
             std::tuple(pos(std::get<0>(b)), std::get<1>(b), std::get<2>(b));
    });
  }
  std::vector<SummaryRow> out;
  for (const auto& k : order) {
    SummaryRow s;
    std::tie(s.method, s.trait, s.group) = k;
    std::vector<double> truth, estimate, seconds;
    for (const auto* r : groups[k]) {
      if (r->truth) ++s.n_truth;
      if (!r->ok && r->failure == Failure::NotFound) {
        // Coverage is of the true items with truth of the trait: a leaf not
        // found that has no truth of it (a real set's length) is not counted.
        if (r->truth) ++s.n_unmatched;
        continue;
      }
      if (!r->ok) {
        ++s.n_failed;
        if (r->failure != Failure::Error) ++s.failed_by_status[failure_name(r->failure)];
        // A killed unit's seconds are the limit or the moment it died, not a
        // method's running time.
        if (!r->load_failed && r->failure == Failure::Error) seconds.push_back(r->seconds);
        continue;
      }
      seconds.push_back(r->seconds);
      if (!r->truth) {
        ++s.n_no_truth;
        continue;
      }
      truth.push_back(*r->truth);
      estimate.push_back(*r->estimate);
    }
    if (!seconds.empty()) s.median_seconds = median(std::move(seconds));
    if (trait_info(s.trait).level == Level::Leaf) {
      if (by_group) {
        if (auto it = run.spurious_leaves.find(s.group); it != run.spurious_leaves.end()) s.n_spurious = it->second;
      } else {
        for (const auto& [group, n] : run.spurious_leaves) s.n_spurious += n;
      }
    }
    BootstrapOptions b = bootstrap;
    // Each summary row gets its own stream, stable under reordering.
    b.seed = derive_seed(bootstrap.seed, s.method, std::string(trait_id(s.trait)) + "/" + s.group);
    s.agreement = agreement(truth, estimate, b);
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<CalibrationRow> calibrate(const RunResult& run) {
  std::vector<std::pair<std::string, Trait>> order;
  std::map<std::pair<std::string, Trait>, std::pair<std::vector<double>, std::vector<double>>> data;
  for (const auto& r : run.rows) {
    const auto key = std::make_pair(r.method, r.trait);
    auto [it, fresh] = data.try_emplace(key);
    if (fresh) order.push_back(key);
    if (r.ok && r.truth) {
      it->second.first.push_back(*r.estimate);
      it->second.second.push_back(*r.truth);
    }
  }
  std::vector<CalibrationRow> out;
  for (const auto& key : order) {
    const auto& [x, y] = data[key];
    for (auto fit : {&fit_linear, &fit_power, &fit_power_offset}) {
      try {
        out.push_back({key.first, key.second, (*fit)(x, y)});
      } catch (const Error&) {
        // Not fittable on these data (documented above): no row.
      }
    }
  }
  return out;
}

}  // namespace tb
