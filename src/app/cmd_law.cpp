#include <fmt/format.h>

#include <memory>

#include "app/commands.hpp"
#include "io/atomic_file.hpp"
#include "input/case.hpp"
#include "lab/law_driver.hpp"

namespace cdem {

void add_law_command(CLI::App& app, Ranks ranks) {
  struct Options {
    std::string file, out_dir;
    CommonOptions common;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("law", "Drive ONE interaction (two spheres) along a prescribed relative motion "
                                            "and write DIR/law.csv (docs/design.md \"Law file\")");
  cmd->add_option("LAW.yaml", opt->file, "Law file: pair, material, path")->required();
  cmd->add_option("-o,--output", opt->out_dir, "Output directory (created if needed)")->required();
  add_common_options(*cmd, opt->common);
  cmd->callback([opt, ranks] {
    if (ranks->rank() != 0) return;  // two spheres: the first rank drives them, the others wait
    apply_threads(opt->common);
    const LawCase law = load_law_case(opt->file, opt->common.overrides);
    ensure_directory(opt->out_dir);
    AtomicFileWriter csv(opt->out_dir + "/law.csv");
    csv.append(law_csv_header());
    LawRow last;
    std::string buffer;  // rows go out in blocks: one write per 64 kB
    drive_law(law, [&](const LawRow& r) {
      buffer += law_csv_row(r);
      if (buffer.size() > 65536) {
        csv.append(buffer);
        buffer.clear();
      }
      last = r;
    });
    csv.append(buffer);
    csv.commit();
    fmt::print("law: {} steps, final state {}, Fn = {:.6g} N, |Fs| = {:.6g} N, |M| = {:.6g} N.m -> {}/law.csv\n",
               last.step, last.state, last.normal_force + 0.0, norm(last.shear_force),
               norm(last.rolling_moment), opt->out_dir);
  });
}

}  // namespace cdem
