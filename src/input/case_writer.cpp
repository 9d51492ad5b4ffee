#include "input/case_writer.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <sstream>

#include "input/yaml_schema.hpp"

namespace cdem {

namespace {

std::string exact(double v) { return fmt::format("{:.17g}", v); }

}  // namespace

std::string case_with_material(const std::string& case_file, const std::vector<std::string>& overrides,
                               const Material& m, const std::vector<std::string>& tests, const std::string& header) {
  const yaml::Document doc(case_file, "case", overrides);
  YAML::Node root = YAML::Clone(doc.tree());
  YAML::Node mat(YAML::NodeType::Map);
  mat["young_modulus"] = exact(m.young_modulus);
  mat["poisson_ratio"] = exact(m.poisson_ratio);
  mat["density"] = exact(m.density);
  mat["micro_macro"]["alpha"] = exact(m.micro_macro.alpha);
  mat["micro_macro"]["beta"] = exact(m.micro_macro.beta);
  mat["micro_macro"]["gamma"] = exact(m.micro_macro.gamma);
  if (m.stiffness_ratio) mat["stiffness_ratio"] = exact(*m.stiffness_ratio);
  mat["tension_cutoff"] = exact(m.tension_cutoff);
  mat["cohesion"] = exact(m.cohesion);
  mat["softening"] = exact(m.softening);
  if (m.softening_regularisation != SofteningRegularisation::none) {
    mat["softening_regularisation"] = std::string(enum_name(m.softening_regularisation));
    mat["softening_reference_length"] = exact(m.softening_reference_length);
  }
  mat["friction_angle_cohesive"] = exact(m.friction_angle_cohesive);
  mat["friction_angle_contact"] = exact(m.friction_angle_contact);
  mat["mtl"]["enabled"] = m.mtl.enabled;
  mat["mtl"]["beta_r"] = exact(m.mtl.beta_r);
  mat["mtl"]["eta"] = exact(m.mtl.eta);
  mat["mtl"]["frame"] = m.mtl.frame == RollingFrame::carried ? "carried" : "paper_literal";
  mat["model"] = m.model;
  root["material"] = mat;
  // A relative specimen file is relative to the case's folder: make it absolute for the new folder.
  if (root["specimen"] && root["specimen"]["file"]) {
    const std::filesystem::path file = root["specimen"]["file"].as<std::string>();
    if (file.is_relative())
      root["specimen"]["file"] = std::filesystem::absolute(std::filesystem::path(case_file).parent_path() / file)
                                     .lexically_normal()
                                     .string();
  }
  YAML::Node types(YAML::NodeType::Sequence);
  for (const auto& t : tests) types.push_back(t);
  root["test"]["type"] = types;
  root["test"]["type"].SetStyle(YAML::EmitterStyle::Flow);
  YAML::Emitter out;
  out << root;
  std::string text;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) text += "# " + line + "\n";
  return text + out.c_str() + "\n";
}

}  // namespace cdem
