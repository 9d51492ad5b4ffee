#include "assembly/assembly.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/pair_search.hpp"

namespace cdem {
namespace {

constexpr double max_lambda = 3.0;

struct Bounds {
  Vec3 lo, hi;
};

Bounds sphere_bounds(const SpherePacking& s) {
  Bounds b{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
  for (std::size_t i = 0; i < s.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = std::min(b.lo[k], s.centre[i][k] - s.radius[i]);
      b.hi[k] = std::max(b.hi[k], s.centre[i][k] + s.radius[i]);
    }
  return b;
}

// Smallest lambda whose counted coordination reaches the target, by bisection. `weight[k]` is what
// the k-th pair in the order of D/(Ra+Rb) adds to the count's link ends (2 for all DEs; the number
// of its two DEs that are interior for the interior count), and `counted` the DEs counted.
double find_lambda(const std::vector<double>& sorted_ratio, const std::vector<double>& weight_sum, double counted,
                   double target_z) {
  auto z_at = [&](double lambda) {
    const auto count = std::upper_bound(sorted_ratio.begin(), sorted_ratio.end(), lambda) - sorted_ratio.begin();
    return weight_sum[static_cast<std::size_t>(count)] / counted;
  };
  double lo = 0, hi = max_lambda;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (z_at(mid) >= target_z ? hi : lo) = mid;
  }
  return hi;
}

// The skin's own interaction coefficients: a DE of the skin gets the ratio D/(Ra+Rb) of its Z-th
// nearest candidate (Z the target coordination, rounded up); the interior DEs keep lambda. A pair is
// linked within the smaller of its DEs' coefficients, so only skin pairs gain links (7 for 5 on the
// reference's first band: a skin DE's farther neighbours are mostly interior). Missing half of its neighbourhood beyond the surface, a skin DE
// otherwise has about 5 links where the interior has 12 (docs/physics-notes.md "The skin").
std::vector<double> skin_lambda(const std::vector<SpherePair>& candidates, const std::vector<double>& ratio,
                                const std::vector<bool>& skin, double lambda, double target) {
  std::vector<std::vector<double>> near(skin.size());
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (skin[candidates[k].a]) near[candidates[k].a].push_back(ratio[k]);
    if (skin[candidates[k].b]) near[candidates[k].b].push_back(ratio[k]);
  }
  const auto z = static_cast<std::size_t>(std::ceil(target));
  std::vector<double> out(skin.size(), lambda);
  for (std::size_t i = 0; i < skin.size(); ++i) {
    if (!skin[i] || near[i].empty()) continue;
    auto& r = near[i];
    const std::size_t k = std::min(z, r.size()) - 1;
    std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(k), r.end());
    out[i] = std::max(lambda, r[k]);
  }
  return out;
}

// The assembly's candidate pairs within scale (Ra + Rb), in (a, b) order, each with its ratio
// D / (Ra + Rb); and the ratios sorted (ties in pair order) with the prefix sums of the link ends
// they add to the count (2 a pair over all DEs; its interior DEs for the interior count).
struct Candidates {
  std::vector<SpherePair> pairs;
  std::vector<double> ratio;
  std::vector<double> sorted_ratio, weight_sum;
};

constexpr double first_search_scale = 1.6;  // lambda is about 1.4 for Z = 12 (docs/model.md 1.2)

Candidates candidates_within(const SpherePacking& packing, const std::vector<std::uint32_t>& source_index,
                             const std::vector<bool>& near_surface, bool over_all, double scale) {
  Candidates c;
  c.pairs = sphere_pairs_within(packing.centre, packing.radius, scale, 0.0);
  c.ratio.resize(c.pairs.size());
  for (std::size_t k = 0; k < c.pairs.size(); ++k) {
    const SpherePair& p = c.pairs[k];
    c.ratio[k] = p.distance / (packing.radius[p.a] + packing.radius[p.b]);
    if (c.ratio[k] < 1e-6)  // no normal, and Kn = E Sint / D_init would be infinite
      throw InputError(fmt::format("spheres {} and {} of the packing have the same centre (distance {:.3g} m): "
                                   "remove the duplicate", source_index[p.a], source_index[p.b], p.distance));
  }
  std::vector<std::uint32_t> order(c.pairs.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<std::uint32_t>(k);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) { return c.ratio[i] < c.ratio[j]; });
  c.sorted_ratio.resize(order.size());
  c.weight_sum.assign(order.size() + 1, 0.0);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const SpherePair& p = c.pairs[order[k]];
    c.sorted_ratio[k] = c.ratio[order[k]];
    const double w = over_all ? 2.0 : double(!near_surface[p.a]) + double(!near_surface[p.b]);
    c.weight_sum[k + 1] = c.weight_sum[k] + w;
  }
  return c;
}

// Whether the pairs within `scale` decide as all those within max_lambda would. The search finds
// every pair of ratio <= sure (the margin covers the rounding of the ratio). If the count reaches
// the target at sure, every bisection step gives the same verdict on both lists (below sure they
// hold the same pairs; above it both reach the target), so lambda is the same and lies below sure,
// and so do the links. (A linked skin also needs each skin DE's Z nearest candidates: it searches
// the whole range.)
bool candidates_suffice(const Candidates& c, double scale, double counted, double target) {
  const double sure = scale * (1 - 1e-9);
  const auto below = std::upper_bound(c.sorted_ratio.begin(), c.sorted_ratio.end(), sure) - c.sorted_ratio.begin();
  return c.weight_sum[static_cast<std::size_t>(below)] / counted >= target;
}

// Distance from each centre to the nearest face of the box [lo, hi].
std::vector<double> box_surface_distance(const SpherePacking& s, const Bounds& b) {
  std::vector<double> d(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    double m = INFINITY;
    for (int k = 0; k < 3; ++k) m = std::min({m, s.centre[i][k] - b.lo[k], b.hi[k] - s.centre[i][k]});
    d[i] = std::max(0.0, m);
  }
  return d;
}

// Bands of half a mean radius out to twice the interior depth, then everything deeper.
std::vector<CoordinationBand> coordination_profile(const std::vector<double>& distance, const std::vector<int>& degree,
                                                   double r_mean, double interior_reach) {
  const double width = 0.5 * r_mean;
  const int n_bands = std::max(1, static_cast<int>(std::ceil(2 * interior_reach / width)));
  std::vector<CoordinationBand> bands(n_bands + 1);
  std::vector<double> links(bands.size(), 0);
  for (int k = 0; k <= n_bands; ++k) {
    bands[k].from = k * width;
    bands[k].to = k < n_bands ? (k + 1) * width : INFINITY;
  }
  for (std::size_t i = 0; i < distance.size(); ++i) {
    const int k = distance[i] >= n_bands * width ? n_bands : static_cast<int>(distance[i] / width);
    ++bands[k].particles;
    links[k] += degree[i];
  }
  for (std::size_t k = 0; k < bands.size(); ++k)
    bands[k].coordination = bands[k].particles > 0 ? links[k] / static_cast<double>(bands[k].particles) : 0.0;
  return bands;
}

// Interleaves the low 21 bits of x, y, z (a Morton code).
std::uint64_t morton_code(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  auto spread = [](std::uint64_t v) {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  };
  return spread(x) | spread(y) << 1 | spread(z) << 2;
}

// Neighbours in space become neighbours in memory: the laws then read particle data that is
// already in cache. Cells of one mean radius along a Z-order curve; ties keep the input order.
std::vector<std::uint32_t> spatial_order(const SpherePacking& s, const Bounds& b) {
  double r_mean = 0;
  for (double r : s.radius) r_mean += r / static_cast<double>(s.size());
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    std::uint32_t cell[3];
    for (int k = 0; k < 3; ++k)
      cell[k] = static_cast<std::uint32_t>(std::min((s.centre[i][k] - b.lo[k]) / r_mean, double(0x1fffff)));
    keyed[i] = {morton_code(cell[0], cell[1], cell[2]), static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> order(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) order[i] = keyed[i].second;
  return order;
}

}  // namespace

void release_links(Assembly& a) {
  std::vector<std::array<std::uint32_t, 2>>().swap(a.links);  // swap: clear() would keep the capacity
  std::vector<double>().swap(a.link_distance);
}

double Assembly::volume() const {
  return (box_max.x - box_min.x) * (box_max.y - box_min.y) * (box_max.z - box_min.z);
}

Assembly assemble(const SpherePacking& input, const AssemblyOptions& options) {
  const std::size_t n = input.size();
  if (n < 2) throw InputError(fmt::format("the packing has {} sphere(s): at least 2 are needed", n));
  for (std::size_t i = 0; i < n; ++i)
    if (!(input.radius[i] > 0) || !is_finite(input.centre[i]))
      throw InputError(fmt::format("sphere {} of the packing has radius {} or a non-finite centre", i, input.radius[i]));

  Assembly out;
  const Bounds b = sphere_bounds(input);
  out.source_index = spatial_order(input, b);
  for (std::uint32_t i : out.source_index) {
    out.spheres.centre.push_back(input.centre[i]);
    out.spheres.radius.push_back(input.radius[i]);
  }
  const SpherePacking& packing = out.spheres;

  // Surface distances, in the new numbering.
  if (!options.surface_distance.empty() && options.surface_distance.size() != n)
    throw InputError(fmt::format("assembly: surface_distance has {} values for {} spheres",
                                 options.surface_distance.size(), n));
  if (options.surface_distance.empty()) {
    out.surface_distance = box_surface_distance(packing, b);
  } else {
    out.surface_distance.resize(n);
    for (std::size_t i = 0; i < n; ++i) out.surface_distance[i] = options.surface_distance[out.source_index[i]];
  }
  double r_max = 0, r_sum = 0;
  for (double r : packing.radius) r_max = std::max(r_max, r), r_sum += r;
  const double interior_reach = options.interior_depth * r_max;
  out.near_surface.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.near_surface[i] = !(out.surface_distance[i] > interior_reach);
  out.interior_particles = static_cast<std::size_t>(std::count(out.near_surface.begin(), out.near_surface.end(), false));
  const bool over_all = options.coordination_over == CoordinationCount::all;
  const double counted = over_all ? static_cast<double>(n) : static_cast<double>(out.interior_particles);

  // The pairs within a search scale that widens until it holds every pair the links can need: all
  // pairs within 3 (Ra + Rb) are ~10 times more than those within lambda, and they set the memory
  // peak of a large specimen. The answer is that of the widest search (see candidates_suffice).
  Candidates found;
  // A linked skin's corner and edge DEs need about 2.5-3 (Ra + Rb) to find their Z nearest: it
  // searches the whole range at once rather than three times narrower first.
  const double first_scale = options.link_skin ? max_lambda : first_search_scale;
  for (double scale = first_scale;; scale = std::min(max_lambda, scale * 1.25)) {
    found = {};  // before the wider search, not after it
    found = candidates_within(packing, out.source_index, out.near_surface, over_all, scale);
    if (counted == 0)
      throw InputError(fmt::format("specimen.coordination_over = interior: no DE of the packing lies deeper than {:.3g} m "
                                   "({:g} rmax) from the surface; use coordination_over: all for so thin a specimen",
                                   interior_reach, options.interior_depth));
    if (scale >= max_lambda || candidates_suffice(found, scale, counted, options.coordination)) break;
  }
  if (found.weight_sum.back() / counted < options.coordination)
    throw InputError(fmt::format("specimen.coordination = {}: cannot be reached with lambda <= {} (the packing "
                                 "reaches Z = {:.2f} counted over {} DEs); lower it or use a denser packing",
                                 options.coordination, max_lambda, found.weight_sum.back() / counted, enum_name(options.coordination_over)));
  // lambda >= 1 (docs/model.md 1.2): overlapping pairs are always linked, so that no contact starts prestressed.
  out.lambda = std::max(1.0, find_lambda(found.sorted_ratio, found.weight_sum, counted, options.coordination));
  out.coordination_over = options.coordination_over;
  const std::vector<SpherePair>& candidates = found.pairs;
  const std::vector<double>& ratio = found.ratio;

  const std::vector<double> own = options.link_skin
                                      ? skin_lambda(candidates, ratio, out.near_surface, out.lambda, options.coordination)
                                      : std::vector<double>(n, out.lambda);
  auto linked = [&](std::size_t k) { return ratio[k] <= std::min(own[candidates[k].a], own[candidates[k].b]); };
  std::size_t n_links = 0;
  for (std::size_t k = 0; k < candidates.size(); ++k) n_links += linked(k);
  out.links.reserve(n_links);
  out.link_distance.reserve(n_links);
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (!linked(k)) continue;
    const SpherePair& p = candidates[k];
    out.links.push_back({p.a, p.b});
    out.link_distance.push_back(p.distance);
  }
  out.coordination = 2.0 * static_cast<double>(out.links.size()) / static_cast<double>(n);

  out.box_min = b.lo;
  out.box_max = b.hi;
  double solid = 0;
  for (double r : packing.radius) solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  out.specimen_volume = options.specimen_volume > 0 ? options.specimen_volume : out.volume();
  out.compactness = solid / out.specimen_volume;

  std::vector<int> degree(n, 0);
  for (const auto& l : out.links) ++degree[l[0]], ++degree[l[1]];
  double interior_links = 0;
  out.group.assign(n, specimen_group);
  for (std::size_t i = 0; i < n; ++i) {
    if (!out.near_surface[i]) interior_links += degree[i];
    const Vec3& c = packing.centre[i];
    if (c.x < b.lo.x + options.platen_thickness) out.group[i] = platen_low_x;
    else if (c.x > b.hi.x - options.platen_thickness) out.group[i] = platen_high_x;
  }
  out.coordination_interior = out.interior_particles > 0 ? interior_links / static_cast<double>(out.interior_particles) : 0.0;
  out.coordination_profile = coordination_profile(out.surface_distance, degree, r_sum / static_cast<double>(n), interior_reach);
  return out;
}


}  // namespace cdem
