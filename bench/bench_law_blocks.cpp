// Micro-benchmark of the law phase over a whole list of links, as the solver runs it: a jittered
// FCC packing with links at Z = 12, spheres moving at small random velocities that reverse every
// 256 passes so that the links stay intact.
//   build/cdem_microbench --benchmark_filter=LawPhase
#include <benchmark/benchmark.h>

#include <random>

#include "assembly/assembly.hpp"
#include "laws/stiffness.hpp"
#include "solver/law_blocks.hpp"
#include "support/cluster.hpp"
#include "support/lattice_packing.hpp"

namespace {

using namespace cdem;

struct Workload {
  Particles particles;
  InteractionList links;
  LawSettings settings;
  double dt = 4e-7;
};

Workload make_workload(int cells) {
  const Material m;
  const Assembly a =
      assemble(testing::fcc_packing(cells, cells, cells, 0.02, 0.005, 0.0075, 0.08, 3), AssemblyOptions{});
  Workload w{testing::particles_of(a, 2400 / 0.64, false), testing::intact_links(a), law_settings(m)};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t i = 0; i < w.particles.size(); ++i) {
    w.particles.velocity[i] = {1e-3 * u(rng), 1e-3 * u(rng), 1e-3 * u(rng)};
    w.particles.angular_velocity[i] = {0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)};
  }
  return w;
}

void reverse_motion(Workload& w) {
  for (std::size_t i = 0; i < w.particles.size(); ++i) {
    w.particles.velocity[i] = -w.particles.velocity[i];
    w.particles.angular_velocity[i] = -w.particles.angular_velocity[i];
  }
}

template <bool blocks>
void LawPhase(benchmark::State& state) {
  Workload w = make_workload(static_cast<int>(state.range(0)));
  long pass = 0;
  LawEvents events;
  ActionBlock out;  // the actions of one block, as the law phase keeps them
  for (auto _ : state) {
    if (++pass % 256 == 0) reverse_motion(w);
    if constexpr (blocks) {
      for (std::size_t j = 0; j < link_blocks(w.links.size()); ++j)
        evaluate_law_block<CohesiveMtlModel>(w.links, j, w.particles, w.settings, w.dt, events, out);
    } else {
      for (std::size_t k = 0; k < w.links.size(); ++k)
        evaluate_scalar_law<CohesiveMtlModel>(w.links, k, w.particles, w.settings, w.dt, events, out);
    }
    benchmark::ClobberMemory();
  }
  if (events.tensile + events.shear > 0) state.SkipWithError("links broke: the workload is no longer the hot path");
  state.SetItemsProcessed(state.iterations() * static_cast<long>(w.links.size()));
  state.counters["links"] = static_cast<double>(w.links.size());
}

void LawPhaseBlocks(benchmark::State& state) { LawPhase<true>(state); }
void LawPhaseScalar(benchmark::State& state) { LawPhase<false>(state); }
// 4 cells a side: 256 spheres, 1 500 links (in the L2 cache); 8: 2 048 spheres, 12 000 links.
BENCHMARK(LawPhaseBlocks)->Arg(4)->Arg(8);
BENCHMARK(LawPhaseScalar)->Arg(4)->Arg(8);

}  // namespace
