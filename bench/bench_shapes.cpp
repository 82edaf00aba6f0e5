// Cost of the shape stage: markers and fillings of the paper's spheroid of aspect ratio 2.5.
#include <benchmark/benchmark.h>

#include "core/runtime/runtime.hpp"
#include "core/shapes/filling_quality.hpp"
#include "core/shapes/primitives.hpp"
#include "core/shapes/sphere_filling.hpp"

namespace {

using namespace shapeflow;

void markers(benchmark::State& state) {
  const Spheroid s = Spheroid::from_d_eq(1.0, 2.5);
  std::size_t count = 0;
  for (auto _ : state) count = s.surface_markers(1.0 / double(state.range(0))).size();
  state.counters["markers"] = double(count);
  state.counters["markers/s"] =
      benchmark::Counter(double(count), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(markers)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);

void filling(benchmark::State& state) {
  const Spheroid s = Spheroid::from_d_eq(1.0, 2.5);
  for (auto _ : state) benchmark::DoNotOptimize(fill_with_spheres(s, int(state.range(0))));
  state.counters["spheres"] = double(state.range(0));
}
BENCHMARK(filling)->Arg(8)->Arg(32)->Unit(benchmark::kMillisecond);

void filling_quality(benchmark::State& state) {
  const Spheroid s = Spheroid::from_d_eq(1.0, 2.5);
  const auto spheres = fill_with_spheres(s, 8);
  for (auto _ : state) benchmark::DoNotOptimize(assess_filling(s, spheres, int(state.range(0))));
  state.counters["cells"] = double(state.range(0));
}
BENCHMARK(filling_quality)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  shapeflow::Runtime runtime;
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
