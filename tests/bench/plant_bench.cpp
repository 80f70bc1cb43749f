// Building synthetic plants (leaf meshes, exact projected union, hull) and a
// whole preset sample (plant + scan), per kind: the budget is the full
// lettuce-kinect preset, 63 plants x 18 Kinect views, in under 3 minutes.
#include <benchmark/benchmark.h>

#include "synthetic/plant.hpp"
#include "synthetic/plant_truth.hpp"
#include "synthetic/presets.hpp"

namespace {

// separate: PlantSpec::separate_leaves (the cost of turning crossing leaves;
// off still counts them).
void BM_build_plant(benchmark::State& state, tb::PlantKind kind, int day, bool separate) {
  tb::Rng rng(11);
  tb::PlantDraw draw{kind, day, 0};
  draw.separate_leaves = separate;
  const auto spec = tb::random_plant_spec(draw, rng);
  std::size_t triangles = 0;
  int turned = 0, crossing = 0;
  for (auto _ : state) {
    auto plant = tb::build_plant(spec);
    triangles = plant.scene.mesh.faces.size();
    turned = plant.leaves_turned;
    crossing = plant.leaves_crossing;
    benchmark::DoNotOptimize(plant.truth);
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["leaves_turned"] = turned;
  state.counters["leaves_crossing"] = crossing;
}

void BM_projected_union(benchmark::State& state) {
  tb::Rng rng(11);
  const auto plant = tb::build_plant(tb::random_plant_spec({tb::PlantKind::Lettuce, 71, 0}, rng));
  std::vector<const tb::TriangleMesh*> blades;
  for (const auto& l : plant.leaves) blades.push_back(&l.blade);
  for (auto _ : state) benchmark::DoNotOptimize(tb::projected_union_area(blades));
}

void BM_preset_sample(benchmark::State& state, const char* preset) {
  const auto& p = tb::find_preset(preset);
  int i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(tb::make_sample(p, i++ % 7, 1).scan.size());
}

}  // namespace

BENCHMARK_CAPTURE(BM_build_plant, maize_v3, tb::PlantKind::Maize, 50, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_build_plant, lettuce_day71, tb::PlantKind::Lettuce, 71, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_build_plant, maranta, tb::PlantKind::Maranta, 50, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_build_plant, maranta_separated, tb::PlantKind::Maranta, 50, true)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_projected_union)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_preset_sample, lettuce_kinect, "lettuce-kinect")->Unit(benchmark::kMillisecond)->Iterations(7);
