#include "calibration/monotone_root.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace cdem {

namespace {

bool close_enough(const RootProblem& p, double y) { return std::abs(y - p.target) <= p.tolerance * std::abs(p.target); }

// The samples sorted by x must be monotone, all rising or all falling.
void check_monotone(const RootProblem& p, std::vector<RootSample> s) {
  std::sort(s.begin(), s.end(), [](const RootSample& a, const RootSample& b) { return a.x < b.x; });
  int sign = 0;
  std::size_t last = 0;  // the sample that set the sign
  for (std::size_t k = 1; k < s.size(); ++k) {
    const double dy = s[k].y - s[k - 1].y;
    if (std::abs(dy) <= p.noise) continue;
    const int d = dy > 0 ? 1 : -1;
    if (sign != 0 && d != sign)
      throw RootError(fmt::format("{} is not monotone in {}: {} = {:.6g} at {:.6g}, {:.6g} at {:.6g}, {:.6g} at {:.6g}; "
                                  "narrow the bounds of {} or change the other parameters",
                                  p.response, p.parameter, p.response, s[last].y, s[last].x, s[k - 1].y, s[k - 1].x,
                                  s[k].y, s[k].x, p.parameter),
                      false);
    sign = d;
    last = k - 1;
  }
}

}  // namespace

RootResult find_monotone_root(const RootProblem& p, const std::function<double(double)>& f) {
  RootResult r;
  auto eval = [&](double x) {
    const RootSample s{x, f(x)};
    r.samples.push_back(s);
    if (r.samples.size() == 1 || std::abs(s.y - p.target) < std::abs(r.best.y - p.target)) r.best = s;
    check_monotone(p, r.samples);
    return s;
  };
  auto unreachable = [&] {
    double y_lo = r.samples.front().y, y_hi = y_lo;
    for (const RootSample& s : r.samples) y_lo = std::min(y_lo, s.y), y_hi = std::max(y_hi, s.y);
    return RootError(fmt::format("{} = {:.6g} is out of reach: {} in [{:.6g}, {:.6g}] gave {} from {:.6g} to {:.6g}; "
                                 "widen the bounds of {} or change the target",
                                 p.response, p.target, p.parameter, p.lo, p.hi, p.response, y_lo, y_hi, p.parameter),
                     true);
  };
  RootSample a = eval(std::clamp(p.first, p.lo, p.hi)), b = a;
  while (!close_enough(p, r.best.y) && static_cast<int>(r.samples.size()) < p.max_evaluations) {
    // The bracket: the samples closest to the target from below and from above.
    std::optional<RootSample> below, above;
    for (const RootSample& s : r.samples) {
      if (s.y < p.target && (!below || s.y > below->y)) below = s;
      if (s.y > p.target && (!above || s.y < above->y)) above = s;
    }
    double next;
    if (r.samples.size() == 1)
      next = p.proportional_start && b.y != 0 ? b.x * p.target / b.y : b.x * (p.target > b.y ? 1.1 : 0.9);
    else if (b.y != a.y)
      next = b.x + (p.target - b.y) * (b.x - a.x) / (b.y - a.y);  // secant
    else
      next = 0.5 * (a.x + b.x);
    if (below && above) {
      const double lo = std::min(below->x, above->x), hi = std::max(below->x, above->x);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // the secant left the bracket
    }
    next = std::clamp(next, p.lo, p.hi);
    if (std::any_of(r.samples.begin(), r.samples.end(), [&](const RootSample& s) { return s.x == next; })) {
      if (next == p.lo || next == p.hi) throw unreachable();  // clamped onto a bound already tried
      break;                                                  // no new point left between the samples
    }
    a = b;
    b = eval(next);
  }
  r.converged = close_enough(p, r.best.y);
  return r;
}

}  // namespace cdem
