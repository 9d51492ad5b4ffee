// Micro-benchmarks of one interaction evaluation (compute only, data in cache). The main() of
// cdem_microbench is Google Benchmark's (benchmark::benchmark_main).
//   build/cdem_microbench --benchmark_filter=Law
#include <benchmark/benchmark.h>

#include "laws/cohesive_mtl_law.hpp"
#include "laws/stiffness.hpp"

namespace {

using namespace cdem;

void run_law(benchmark::State& state, bool mtl) {
  Material m;
  m.mtl.enabled = mtl;
  const double ra = 0.006, rb = 0.004, d0 = 0.0125;
  const InteractionConstants c = interaction_constants(ra, rb, d0, m);
  const LawSettings s = law_settings(m);
  InteractionHistory h;
  h.state = InteractionState::intact;
  PairKinematics k{{0, 0, 0}, {d0, 0, 0}, ra, rb, {0, 0, 0}, {1e-3, 2e-4, -1e-4}, {0.1, 0.2, 0.3}, {-0.2, 0.1, 0.05}, 1e-7};
  long i = 0;
  for (auto _ : state) {
    // A slow oscillation inside the elastic range keeps the link intact.
    const double phase = (i++ & 1023) < 512 ? 1.0 : -1.0;
    k.velocity_b = {phase * 1e-3, phase * 2e-4, -phase * 1e-4};
    k.position_b += k.velocity_b * k.dt;
    PairActions a = evaluate_interaction(k, c, s, h);
    benchmark::DoNotOptimize(a);
  }
  state.SetItemsProcessed(state.iterations());
}

void LawCohesiveWithMtl(benchmark::State& state) { run_law(state, true); }
void LawCohesiveWithoutMtl(benchmark::State& state) { run_law(state, false); }
BENCHMARK(LawCohesiveWithMtl);
BENCHMARK(LawCohesiveWithoutMtl);

}  // namespace
