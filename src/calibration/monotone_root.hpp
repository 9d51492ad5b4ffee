// Root finding on a monotone response that costs a virtual test per evaluation: x such that
// f(x) = target within a relative tolerance, from a first guess, with as few evaluations as the
// response allows. The second point assumes f proportional to x (ft to T, E to the input modulus),
// then secant steps, kept inside the bracket once one is known (bisection when a step leaves it).
#pragma once
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace cdem {

struct RootSample {
  double x = 0, y = 0;
};

struct RootProblem {
  std::string parameter, response;  // names for messages, e.g. "material.tension_cutoff", "ft"
  double target = 0;
  double lo = 0, hi = 0;            // bounds of x
  double first = 0;                 // the first guess, in [lo, hi]
  double tolerance = 0.01;          // |f - target| <= tolerance |target|
  int max_evaluations = 8;
  bool proportional_start = true;   // second point x1 = x0 target / f(x0); else a 10 % step
  double noise = 0;                 // a reversal smaller than this is scatter, not a non-monotone response
};

struct RootResult {
  RootSample best;                  // the sample closest to the target
  bool converged = false;
  std::vector<RootSample> samples;  // in the order evaluated
};

// Thrown when the samples show a response that is not monotone, or when the target lies outside
// what the bounds reach (the message gives the range reached).
class RootError : public std::runtime_error {
 public:
  RootError(const std::string& what, bool unreachable) : std::runtime_error(what), unreachable_(unreachable) {}
  bool unreachable() const { return unreachable_; }

 private:
  bool unreachable_;
};

// `f` runs an evaluation; the result says whether it converged within max_evaluations.
RootResult find_monotone_root(const RootProblem& p, const std::function<double(double)>& f);

}  // namespace cdem
