// cdem: DEM of concrete with a Moment Transfer Law. Exit status: 0 success, 1 the run failed,
// 2 bad input (docs/design.md "Command line").
#include <fmt/format.h>

#include <exception>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/floating_point.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cdem " CDEM_VERSION ": Discrete Element simulation of concrete with a Moment Transfer Law "
               "(Omar & Daudeville 2026). SI units: m, Pa, kg, s; angles in degrees."};
  app.set_version_flag("--version", "cdem " CDEM_VERSION);
  app.require_subcommand(1);
  cdem::add_pack_command(app);
  cdem::add_run_command(app);
  cdem::add_sweep_command(app);
  cdem::add_calibrate_command(app);
  cdem::add_law_command(app);
  cdem::add_bench_command(app);
  try {
    cdem::flush_subnormals_to_zero();
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const cdem::Interrupted& e) {
    fmt::print(stderr, "cdem: {}\n", e.what());
    return 128 + e.signal;  // the shell's convention: 130 for SIGINT, 143 for SIGTERM
  } catch (const cdem::InputError& e) {
    fmt::print(stderr, "cdem: error: {}\n", e.what());
    return 2;
  } catch (const cdem::RunError& e) {
    fmt::print(stderr, "cdem: run failed: {}\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "cdem: run failed: {}\n", e.what());
    return 1;
  }
  return 0;
}
