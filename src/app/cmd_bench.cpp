#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <memory>

#include "app/commands.hpp"
#include "app/input_context.hpp"
#include "input/case.hpp"
#include "lab/specimen.hpp"
#include "lab/uniaxial_setup.hpp"

namespace cdem {

void add_bench_command(CLI::App& app) {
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
  cmd->callback([opt] {
    apply_threads(opt->common);
    const Case c = load_case(opt->file, opt->common.overrides);
    const Assembly a = with_case_context(c, opt->common.overrides, [&] { return build_specimen(c); }).assembly;
    Simulation sim = make_uniaxial_simulation(a, c, LoadDirection::compression, strain_rate(c, a, TestKind::compression));
    sim.run(static_cast<std::uint64_t>(opt->warmup));
    const auto t0 = std::chrono::steady_clock::now();
    sim.run(static_cast<std::uint64_t>(opt->steps));
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double steps = static_cast<double>(opt->steps);
    const PhaseTimes& t = sim.phase_times();
    fmt::print(stderr, "bench: dt = {:.4g} s (critical {:.4g} s), lambda = {:.4f}, Z = {:.3f}, broken links {}\n"
                       "bench: seconds (warm-up included): detection {:.3f}, laws {:.3f}, gather {:.3f}, integration {:.3f}\n",
               sim.time_step(), sim.critical_time_step(), a.lambda, a.coordination,
               sim.failures().tensile + sim.failures().shear, t.detection, t.laws, t.gather, t.integration);
    fmt::print("{{\"particles\":{},\"links\":{},\"steps\":{},\"threads\":{},\"threads_at_end\":{},"
               "\"thread_changes\":{},\"wall_s\":{:.6g},\"particle_steps_per_s\":{:.6g},\"link_updates_per_s\":{:.6g}}}\n",
               a.spheres.size(), a.links.size(), opt->steps, omp_get_max_threads(), sim.threads().threads(),
               sim.threads().changes(), wall,
               static_cast<double>(a.spheres.size()) * steps / wall,
               static_cast<double>(a.links.size()) * steps / wall);
  });
}

}  // namespace cdem
