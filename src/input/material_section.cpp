#include "input/material_section.hpp"

#include <string>

#include <fmt/format.h>

#include "laws/models.hpp"

namespace cdem {

Material read_material(yaml::Map m) {
  using yaml::Range;
  Material mat;
  if (m.get("model", mat.model) && !is_interaction_model(mat.model))
    m.fail("model", fmt::format("expected one of {}, got {}", InteractionModels::names(), mat.model));

  yaml::Map mtl = m.section("mtl");
  mtl.get("enabled", mat.mtl.enabled);
  mtl.get("beta_r", mat.mtl.beta_r, Range::in("[]", 0, 1e4));
  mtl.get("eta", mat.mtl.eta, Range::in("[]", 0, 1e4));
  std::string frame;
  if (mtl.get("frame", frame, {"carried", "paper_literal"}))
    mat.mtl.frame = frame == "carried" ? RollingFrame::carried : RollingFrame::paper_literal;
  mtl.done();

  // The coefficients belong to the packing and differ with and without the MTL (Eq. 4, Table 4).
  mat.micro_macro = paper_micro_macro(mat.mtl.enabled);
  yaml::Map mm = m.section("micro_macro");
  const Range coefficient = Range::in("(]", 0, 1e3);
  mm.get("alpha", mat.micro_macro.alpha, coefficient);
  mm.get("beta", mat.micro_macro.beta, coefficient);
  mm.get("gamma", mat.micro_macro.gamma, coefficient);
  mm.done();

  // Physical ranges, wide enough for any cementitious or rock material, narrow enough to catch a
  // value given in another unit (30 for 30 GPa) or an overflow (1e308).
  m.get("young_modulus", mat.young_modulus, Range::in("[]", 1e6, 1e13).in_units("Pa (30 GPa is 30e9)"));
  const bool nu_given = m.get("poisson_ratio", mat.poisson_ratio);
  m.get("density", mat.density, Range::in("[]", 100, 1e5).in_units("kg/m^3"));
  m.get("tension_cutoff", mat.tension_cutoff, Range::in("(]", 0, 1e10).in_units("Pa (4 MPa is 4e6)"));
  m.get("cohesion", mat.cohesion, Range::in("[]", 0, 1e11).in_units("Pa (40 MPa is 40e6)"));
  m.get("softening", mat.softening, Range::in("[]", 0, 1e4));  // zeta: the paper's 2 to 30
  m.get("softening_regularisation", mat.softening_regularisation);
  if (m.get("softening_reference_length", mat.softening_reference_length, Range::in("(]", 0, 10).in_units("m (1.2 cm is 0.012)")) &&
      mat.softening_regularisation == SofteningRegularisation::none)
    m.fail("softening_reference_length", "applies with softening_regularisation: fracture_energy only: remove the key, or set it");
  m.get("friction_angle_cohesive", mat.friction_angle_cohesive, Range::in("[)", 0, 90));
  m.get("friction_angle_contact", mat.friction_angle_contact, Range::in("[)", 0, 90));
  m.get("stiffness_ratio", mat.stiffness_ratio, Range::in("[]", 0, 1));
  m.done();

  // Eq. 2: Ks/Kn = (1 - alpha nu) / (1 + nu), so Ks >= 0 needs nu < 1/alpha.
  const double nu_max = 1.0 / mat.micro_macro.alpha;
  if (!(mat.poisson_ratio >= 0 && mat.poisson_ratio < nu_max)) {
    const std::string got =
        nu_given ? m.value("poisson_ratio").Scalar() : fmt::format("{:g} (the default)", mat.poisson_ratio);
    m.fail("poisson_ratio",
           fmt::format("expected a number in [0, 1/alpha = {:.4g}) (Ks >= 0 needs nu < 1/alpha), got {}", nu_max, got));
  }
  return mat;
}

}  // namespace cdem
