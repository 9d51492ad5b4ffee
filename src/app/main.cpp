// cdem: DEM of concrete with a Moment Transfer Law. Exit status: 0 success, 1 the run failed,
// 2 bad input (docs/design.md "Command line").
#include <fmt/format.h>

#include <cstdlib>
#include <exception>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "core/allocator.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/floating_point.hpp"
#ifdef CDEM_WITH_MPI
#include "parallel/mpi_communicator.hpp"
#endif

namespace {

// Under mpirun, a failure on one rank stops them all with its status (after its message).
[[noreturn]] void stop_all(int status) {
#ifdef CDEM_WITH_MPI
  cdem::abort_all_ranks(status);
#else
  std::exit(status);
#endif
}

}  // namespace

int main(int argc, char** argv) {
#ifdef CDEM_WITH_MPI
  const cdem::MpiSession mpi(argc, argv);
  const cdem::Ranks ranks = std::make_shared<cdem::MpiCommunicator>();
#else
  const cdem::Ranks ranks = cdem::serial_communicator();
#endif
  cdem::fix_allocator_thresholds();  // after MPI's start, which may set them, before the first large array
  const bool several = ranks->size() > 1;
  const std::string who = several ? fmt::format("cdem (rank {} of {})", ranks->rank(), ranks->size()) : "cdem";
  CLI::App app{"cdem " CDEM_VERSION ": Discrete Element simulation of concrete with a Moment Transfer Law "
               "(Omar & Daudeville 2026). SI units: m, Pa, kg, s; angles in degrees."};
  app.set_version_flag("--version", "cdem " CDEM_VERSION);
  app.require_subcommand(1);
  cdem::add_pack_command(app, ranks);
  cdem::add_run_command(app, ranks);
  cdem::add_sweep_command(app, ranks);
  cdem::add_calibrate_command(app, ranks);
  cdem::add_law_command(app, ranks);
  cdem::add_bench_command(app, ranks);
  try {
    cdem::flush_subnormals_to_zero();
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = ranks->rank() == 0 ? app.exit(e) : (e.get_exit_code() == 0 ? 0 : 2);
    return code == 0 ? 0 : 2;  // every rank parsed the same line: no rank is left waiting
  } catch (const cdem::Interrupted& e) {
    fmt::print(stderr, "{}: {}\n", who, e.what());
    if (several) stop_all(128 + e.signal);
    return 128 + e.signal;  // the shell's convention: 130 for SIGINT, 143 for SIGTERM
  } catch (const cdem::InputError& e) {
    fmt::print(stderr, "{}: error: {}\n", who, e.what());
    if (several) stop_all(2);
    return 2;
  } catch (const cdem::RunError& e) {
    fmt::print(stderr, "{}: run failed: {}\n", who, e.what());
    if (several) stop_all(1);
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: run failed: {}\n", who, e.what());
    if (several) stop_all(1);
    return 1;
  }
  return 0;
}
