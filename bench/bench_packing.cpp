// Wall time of the Jerier packing of the paper's reference box (0.45 x 0.20 x 0.20 m, the defaults of
// SpecimenConfig, structured mesh, stopped at compactness 0.615 as the examples are): 4 and 7 tets per
// width. The figures that tests/packing/test_jerier_reference.cpp checks (count, radii, compactness)
// are reported with the time of each stage; the test keeps no timing.
//   build/cdem_microbench --benchmark_filter=JerierReference
// docs/performance.md "Packing": about 0.2 s at 4 tets per width and 1 s at 7 on the CI machine.
#include <benchmark/benchmark.h>

#include "geometry/mesher.hpp"
#include "packing/jerier.hpp"

namespace {

using namespace cdem;

void JerierReference(benchmark::State& state) {
  SpecimenConfig s;
  s.tets_per_width = static_cast<double>(state.range(0));
  PackingStats stats;
  std::size_t spheres = 0, tets = 0;
  for (auto _ : state) {
    state.PauseTiming();  // the Gmsh mesh is not the packing's
    const TetMesh mesh = mesh_specimen(s);
    tets = mesh.tets.size();
    JerierOptions o;
    o.target_volume_compactness = 0.615;
    state.ResumeTiming();
    const SpherePacking packing = jerier_packing(mesh, o, &stats);
    benchmark::DoNotOptimize(packing.radius.data());
    spheres = packing.size();
  }
  state.counters["tets"] = static_cast<double>(tets);
  state.counters["spheres"] = static_cast<double>(spheres);
  state.counters["rmean_cm"] = 100 * stats.rmean;
  state.counters["rmax_over_rmin"] = stats.radius_max / stats.radius_min;
  state.counters["compactness"] = stats.compactness;
  state.counters["seconds"] = stats.seconds;  // the packing's own clock, last iteration
  for (const PackingStage& stage : stats.stages) state.counters["s_" + stage.name] = stage.seconds;
}
BENCHMARK(JerierReference)->Arg(4)->Arg(7)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
