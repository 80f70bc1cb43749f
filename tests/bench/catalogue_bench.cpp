// Every method of the catalogue (methods/catalogue.cpp) at 10k, 100k and 1M
// points, registered from the catalogue itself: a new method is benchmarked
// without a line here. Each runs through its catalogue entry with default
// options and seed 1, as `traitbench run` calls it, on the shared samples of
// tests/support/bench_samples.hpp (leaf methods on bench_leaf, plant methods
// on bench_plant), built outside the timed loop. A method that declines a
// sample is reported with its message (SkipWithError), not timed.
//   build/tests/bench/tb_bench --benchmark_filter='catalogue/lw\.'
// The PCL, CGAL and naive reference computations stay beside their
// methods' own benchmarks in the other files of this folder.
#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include <cstddef>
#include <string>

#include "core/error.hpp"
#include "methods/method.hpp"
#include "support/bench_samples.hpp"

namespace {

void run_method(benchmark::State& state, const tb::Method* method) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const tb::Sample& sample = method->level == tb::Level::Plant ? tb::test::bench_plant(n) : tb::test::bench_leaf(n);
  const tb::MethodCall call{{}, 1};
  for (auto _ : state) {
    try {
      benchmark::DoNotOptimize(method->measure(sample, call));
    } catch (const tb::Error& e) {
      state.SkipWithError(tb::with_owner(method->id, e.what()).c_str());
      break;
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(sample.cloud.size()));
  state.counters["points"] = static_cast<double>(sample.cloud.size());
}

const bool registered = [] {
  for (const tb::Method* m : tb::builtin_methods().all())
    benchmark::RegisterBenchmark(fmt::format("catalogue/{}", m->id).c_str(), run_method, m)
        ->Arg(10'000)
        ->Arg(100'000)
        ->Arg(1'000'000)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(0.2);
  return true;
}();

}  // namespace
