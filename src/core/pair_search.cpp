#include "core/pair_search.hpp"

#include <algorithm>
#include <nanoflann.hpp>

namespace cdem {
namespace {

struct CentreCloud {
  const std::vector<Vec3>& points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][static_cast<int>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

using CentreTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, CentreCloud>,
                                                       CentreCloud, 3, std::uint32_t>;

}  // namespace

std::vector<SpherePair> sphere_pairs_within(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                                            double scale, double pad, double r_max, const PairFilter& keep) {
  const std::size_t n = centres.size();
  if (n < 2) return {};
  r_max = std::max(r_max, *std::max_element(radii.begin(), radii.end()));
  CentreCloud cloud{centres};
  CentreTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  constexpr std::size_t chunk = 256;  // spheres a task: one vector of pairs each, not one a sphere
  const long chunks = static_cast<long>((n + chunk - 1) / chunk);
  std::vector<std::vector<SpherePair>> per_chunk(static_cast<std::size_t>(chunks));
#pragma omp parallel if (n > 2048)
  {
    std::vector<std::pair<std::uint32_t, double>> found;
    nanoflann::SearchParams params(0, 0.0f, false);
#pragma omp for schedule(dynamic, 1)
    for (long c = 0; c < chunks; ++c) {
      auto& out = per_chunk[static_cast<std::size_t>(c)];
      for (std::size_t i = static_cast<std::size_t>(c) * chunk; i < std::min(n, (static_cast<std::size_t>(c) + 1) * chunk); ++i) {
        // A little more than the reach: the tree's pruning rounds, and the exact test below
        // decides, so that the pairs found do not depend on the tree (a part of the set and the
        // whole alike).
        const double reach = (scale * (radii[i] + r_max) + pad) * (1 + 1e-9);
        const double query[3] = {centres[i].x, centres[i].y, centres[i].z};
        found.clear();
        tree.radiusSearch(query, reach * reach, found, params);
        const std::size_t first = out.size();
        for (const auto& [j, d2] : found) {
          if (j <= i) continue;
          const double d = norm(centres[j] - centres[i]);
          if (d <= scale * (radii[i] + radii[j]) + pad && (!keep || keep(static_cast<std::uint32_t>(i), j)))
            out.push_back({static_cast<std::uint32_t>(i), j, d});
        }
        std::sort(out.begin() + static_cast<long>(first), out.end(),
                  [](const SpherePair& p, const SpherePair& q) { return p.b < q.b; });
      }
      out.shrink_to_fit();
    }
  }
  std::size_t total = 0;
  for (const auto& v : per_chunk) total += v.size();
  std::vector<SpherePair> pairs;
  pairs.reserve(total);
  for (auto& v : per_chunk) {
    pairs.insert(pairs.end(), v.begin(), v.end());
    std::vector<SpherePair>().swap(v);  // (the exact reserve saves the growth by doubling)
  }
  return pairs;
}

std::vector<std::vector<std::uint32_t>> points_within(const std::vector<Vec3>& targets,
                                                      const std::vector<Vec3>& queries,
                                                      const std::vector<double>& reach) {
  std::vector<std::vector<std::uint32_t>> out(queries.size());
  if (targets.empty()) return out;
  CentreCloud cloud{targets};
  CentreTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  std::vector<std::pair<std::uint32_t, double>> found;
  const nanoflann::SearchParams params(0, 0.0f, false);
  for (std::size_t q = 0; q < queries.size(); ++q) {
    const double query[3] = {queries[q].x, queries[q].y, queries[q].z};
    found.clear();
    tree.radiusSearch(query, reach[q] * reach[q], found, params);
    for (const auto& f : found) out[q].push_back(f.first);
    std::sort(out[q].begin(), out[q].end());
  }
  return out;
}

}  // namespace cdem
