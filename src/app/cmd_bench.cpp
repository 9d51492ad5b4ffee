#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <memory>

#include <sys/resource.h>

#include "app/commands.hpp"
#include "app/input_context.hpp"
#include "input/case.hpp"
#include "lab/specimen.hpp"
#include "lab/uniaxial_setup.hpp"

namespace cdem {

void add_bench_command(CLI::App& app, Ranks ranks) {
  struct Options {
    std::string file;
    long steps = 2000, warmup = 100;
    CommonOptions common;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("bench", "Run a fixed number of steps of the case's specimen under "
                                              "compression (platens moving, laws as in the case) and print one "
                                              "JSON line of throughput");
  cmd->add_option("CASE.yaml", opt->file, "Case file")->required();
  cmd->add_option("--steps", opt->steps, "Timed steps")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--warmup", opt->warmup, "Untimed steps before")->capture_default_str()->check(CLI::NonNegativeNumber);
  add_common_options(*cmd, opt->common);
  cmd->callback([opt, ranks] {
    apply_threads(opt->common);
    const Case c = load_case(opt->file, opt->common.overrides);
    Assembly a = with_case_context(c, opt->common.overrides, [&] { return build_specimen(c); }).assembly;
    // The bench measures nothing on the assembly: the solver takes it apart as it is built.
    const std::size_t particles = a.spheres.size();
    const double lambda = a.lambda, coordination = a.coordination;
    const double rate = strain_rate(c, a, TestKind::compression);
    Simulation sim = make_uniaxial_simulation(std::move(a), c, LoadDirection::compression, rate, ranks);
    sim.run(static_cast<std::uint64_t>(opt->warmup));
    const double communication_before = ranks->seconds();
    const auto t0 = std::chrono::steady_clock::now();
    sim.run(static_cast<std::uint64_t>(opt->steps));
    // The slowest rank's time is the run's; the ghosts and bytes are the ranks' totals.
    // The peak resident memory of this process since it started (packing included).
    struct rusage usage {};
    ::getrusage(RUSAGE_SELF, &usage);
    const auto peak_bytes = static_cast<std::int64_t>(usage.ru_maxrss) * 1024;  // Linux counts in kB
    double slowest[] = {std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                        ranks->seconds() - communication_before, static_cast<double>(peak_bytes)};
    ranks->max(slowest);
    std::int64_t shared[] = {static_cast<std::int64_t>(sim.domain().ghost_count()),
                             static_cast<std::int64_t>(sim.domain().ghost_bytes_per_step()), peak_bytes};
    ranks->sum(shared);
    const std::size_t links = sim.link_count(), broken = sim.failures().tensile + sim.failures().shear;
    if (ranks->rank() != 0) return;
    const double wall = slowest[0];
    const double steps = static_cast<double>(opt->steps);
    const PhaseTimes& t = sim.phase_times();
    const LawSweep none;
    const LawSweep& sweep = sim.link_sweep() ? *sim.link_sweep() : none;
    fmt::print(stderr, "bench: dt = {:.4g} s (critical {:.4g} s), lambda = {:.4f}, Z = {:.3f}, broken links {}\n"
                       "bench: seconds (warm-up included): detection {:.3f}, laws and sums {:.3f}, zeroing {:.3f}, integration {:.3f}\n"
                       "bench: the links' law phase on the first rank: {} threads, {} boundary particles, {} of {} "
                       "blocks with one, {} slots ({:.1f} MB)\n",
               sim.time_step(), sim.critical_time_step(), lambda, coordination,
               broken, t.detection, t.laws, t.zero_and_energy, t.integration, sweep.ranges(), sweep.boundary_particles(),
               sweep.held_blocks(), link_blocks(sweep.planned_size()), sweep.slots(),
               static_cast<double>(sweep.slots()) * 2 * sizeof(Vec3) / 1e6);
    fmt::print("{{\"particles\":{},\"links\":{},\"steps\":{},\"threads\":{},\"threads_at_end\":{},"
               "\"thread_changes\":{},\"ranks\":{},\"ghosts\":{},\"ghost_fraction\":{:.4g},"
               "\"exchanged_bytes_per_step\":{},\"communication_s\":{:.6g},\"peak_memory_bytes\":{},"
               "\"peak_memory_per_rank_bytes\":{:.0f},\"memory_per_particle_bytes\":{:.0f},"
               "\"wall_s\":{:.6g},\"particle_steps_per_s\":{:.6g},\"link_updates_per_s\":{:.6g}}}\n",
               particles, links, opt->steps, omp_get_max_threads(), sim.threads().threads(),
               sim.threads().changes(), ranks->size(), shared[0],
               static_cast<double>(shared[0]) / static_cast<double>(particles), shared[1], slowest[1], shared[2],
               slowest[2], static_cast<double>(shared[2]) / static_cast<double>(particles), wall,
               static_cast<double>(particles) * steps / wall, static_cast<double>(links) * steps / wall);
  });
}

}  // namespace cdem
