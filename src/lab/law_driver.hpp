// `cdem law`: drives ONE interaction along a prescribed relative motion (DESIGN.md "Law file"),
// kinematically (no inertia), through the same law functions the solver calls.
#pragma once
#include <string>
#include <vector>

#include "io/case.hpp"
#include "laws/interaction.hpp"

namespace cdem {

struct LawRow {
  long step = 0;
  Vec3 displacement_b;  // u, b's centre displacement, m
  Vec3 rotation_a, rotation_b;  // accumulated rotation vectors, rad
  double normal_force = 0;      // Fn, positive in compression, N
  Vec3 shear_force;             // Fs on b, N
  Vec3 rolling_moment;          // Mr on b, N.m
  InteractionState state = InteractionState::none;
  double damage = 0;            // 1 - Kn2/Kn for a link, 1 once broken, 0 for a contact
};

// Row 0 is the pair at rest; then one row per increment of the path.
std::vector<LawRow> drive_law(const LawCase& law);

// The `law.csv` text, header as DESIGN.md.
std::string law_csv(const std::vector<LawRow>& rows);

}  // namespace cdem
