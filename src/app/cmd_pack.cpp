#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/input_context.hpp"
#include "io/atomic_file.hpp"
#include "input/case.hpp"
#include "io/packing_csv.hpp"
#include "io/vtk_writer.hpp"
#include "lab/specimen.hpp"
#include "lab/test_outputs.hpp"

namespace cdem {

void add_pack_command(CLI::App& app, Ranks ranks) {
  struct Options {
    std::string file, out_dir;
    CommonOptions common;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("pack", "Mesh the specimen, pack it with spheres and link them: writes "
                                             "DIR/packing.csv, DIR/packing.vtu and DIR/packing_report.json");
  cmd->add_option("CASE.yaml", opt->file, "Case file (its specimen and material sections)")->required();
  cmd->add_option("-o,--output", opt->out_dir, "Output directory (created if needed)")->required();
  add_common_options(*cmd, opt->common);
  cmd->callback([opt, ranks] {
    if (ranks->rank() != 0) return;  // the packing is serial: under mpirun the first rank makes it, the others wait
    apply_threads(opt->common);
    const Case c = load_case(opt->file, opt->common.overrides);
    SpecimenBuild b = with_case_context(c, opt->common.overrides, [&] { return build_specimen(c); });
    ensure_directory(opt->out_dir);
    remove_orphaned_temporaries(opt->out_dir);
    const Assembly& a = b.assembly;
    std::vector<double> radius = a.spheres.radius, group(a.group.begin(), a.group.end());
    std::vector<double> depth = a.surface_distance, degree(a.spheres.size(), 0.0);
    for (double& d : depth) d = std::isfinite(d) ? d : -1.0;  // -1: deeper than the computed reach
    for (const auto& l : a.links) degree[l[0]] += 1, degree[l[1]] += 1;
    VtuFields fields;
    fields.scalars = {{"radius", &radius}, {"group", &group}, {"surface_distance", &depth}, {"links", &degree}};
    write_file_atomically(opt->out_dir + "/packing.csv", packing_csv(a.spheres));
    write_file_atomically(opt->out_dir + "/packing.vtu", particles_vtu(a.spheres.centre, fields, a.links));
    const auto report = specimen_json(b);
    write_file_atomically(opt->out_dir + "/packing_report.json", report.dump(2) + "\n");
    fmt::print("pack: {} DEs, mean radius {:.4g} m, compactness {:.4f}, lambda {:.4f} (set on the {} count), Z {:.3f} "
               "(interior {:.3f}, {} DEs) -> {}/\n", a.spheres.size(), report["radius_mean"].get<double>(), a.compactness,
               a.lambda, enum_name(a.coordination_over), a.coordination, a.coordination_interior, a.interior_particles,
               opt->out_dir);
  });
}

}  // namespace cdem
