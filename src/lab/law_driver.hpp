// `cdem law`: drives ONE interaction along a prescribed relative motion (docs/design.md "Law file"),
// kinematically (no inertia), through the same law functions the solver calls.
#pragma once
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "lab/law_config.hpp"
#include "core/vec3.hpp"

namespace cdem {

struct LawRow {
  long step = 0;
  Vec3 displacement_b;  // u, b's centre displacement, m
  Vec3 rotation_a, rotation_b;  // accumulated rotation vectors, rad
  double normal_force = 0;      // Fn, positive in compression, N
  Vec3 shear_force;             // Fs on b, N
  Vec3 rolling_moment;          // Mr on b, N.m
  std::string_view state = "none";  // the model's name of the interaction's state
  double damage = 0;            // 1 - Kn2/Kn for a link, 1 once broken, 0 for a contact
};

// Row 0 is the pair at rest; then one row per increment of the path, each handed to `sink` as it
// is made (a path of millions of increments is streamed, never held). Throws RunError naming the
// step and segment when a force or moment is not finite.
void drive_law(const LawCase& law, const std::function<void(const LawRow&)>& sink);
std::vector<LawRow> drive_law(const LawCase& law);  // the rows held: for short paths

// The `law.csv` text (header as docs/design.md), and its rows one at a time.
std::string law_csv_header();
std::string law_csv_row(const LawRow& row);
std::string law_csv(const std::vector<LawRow>& rows);

}  // namespace cdem
