// What `cdem law` drives (the law file, docs/design.md "Law file"). The input stage parses it.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/enum_names.hpp"
#include "core/vec3.hpp"
#include "laws/material.hpp"

namespace cdem {

// How the pair starts: linked (a cohesive link, stress-free at Ra + Rb + gap) or as a contact.
enum class LawLink : std::uint8_t { cohesive, contact };
template <>
struct EnumNames<LawLink> {
  static constexpr std::array<std::string_view, 2> names = {"cohesive", "contact"};
};

// One segment of a law path: the total motion, applied in `steps` equal increments.
struct LawSegment {
  Vec3 translate_b;  // m
  Vec3 rotate_a;     // rad, rotation vector
  Vec3 rotate_b;     // rad
  int steps = 1;
};

struct LawCase {
  std::string file;
  double radius_a = 0.006, radius_b = 0.006, gap = 0;  // m
  LawLink link = LawLink::cohesive;
  Material material;
  std::vector<LawSegment> path;  // `repeat` blocks already expanded, in order
};

}  // namespace cdem
