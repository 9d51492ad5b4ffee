// What the virtual lab measures on a uniaxial test along x (docs/model.md 2, rows "Strain", "D0.5"):
// the specimen strain from the DE displacements, E and nu from the stress-strain curve, and the
// peak with the post-peak ductility D0.5. Pure functions over plain data; every sum runs in index
// order on one thread, so the figures do not depend on the thread count of the run.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/vec3.hpp"

namespace cdem {

// DEs used for the strain fit: not in a platen (group == 0), not flagged near_surface, and at least
// `margin` (m) away from the inner faces of the platen layers x_low_face, x_high_face (judged on the
// initial position). Returns 1 for a selected DE, 0 otherwise. An empty near_surface flags no DE;
// otherwise every vector has one entry per DE (RunError when not).
std::vector<std::uint8_t> interior_particles(const std::vector<Vec3>& initial_position,
                                             const std::vector<std::uint8_t>& group,
                                             const std::vector<bool>& near_surface, double x_low_face,
                                             double x_high_face, double margin);

struct StrainFit {
  // The symmetric part of G, tensor components (not engineering shears: xy = (G_xy + G_yx) / 2),
  // in the order xx, yy, zz, yz, xz, xy; small strain, tension positive.
  std::array<double, 6> strain{};
  double axial() const { return strain[0]; }
  double lateral() const { return 0.5 * (strain[1] + strain[2]); }
  std::size_t particles = 0;  // DEs in the fit
  Vec3 mean_displacement;     // u0: the displacement of the selected DEs' centroid
};

// Least-squares fit of u = u0 + G (X - Xbar) over the selected DEs (docs/model.md 2 "Strain"), with
// u = position - initial_position and X the initial position. Throws RunError when fewer than 4
// DEs, or a degenerate (coplanar) set, are selected, or when the sizes differ.
StrainFit fit_strain(const std::vector<Vec3>& initial_position, const std::vector<Vec3>& position,
                     const std::vector<std::uint8_t>& selected);

struct ElasticFit {
  double young_modulus = 0, poisson_ratio = 0;  // Pa, -
  double stress_low = 0, stress_high = 0;       // the |stress| window used, in the curve's unit
  std::size_t points = 0;                       // curve points in the window
};

// E = slope of stress vs axial strain, nu = -(slope of lateral vs axial strain), by linear least
// squares with intercept over the pre-peak points whose |stress| lies in [low, high] x |peak stress|.
// Pre-peak means the points strictly before the peak index of find_peak (the first maximum of
// |stress|): a softening branch crosses the same window and must not enter the fit.
// Works for both signs: give stress and the two strains in one convention (e.g. a compression curve
// with compressive stress and strains positive, lateral then negative); E < 0 means the stress and
// the axial strain were given with opposite signs. Throws RunError when fewer than 3 points lie in
// the window (the message says to lower the output interval) or when they all share one strain.
ElasticFit fit_elastic(const std::vector<double>& strain_axial, const std::vector<double>& strain_lateral,
                       const std::vector<double>& stress, double low = 0.1, double high = 0.4);

struct PeakResult {
  std::size_t index = 0;  // the first sample of largest |stress|
  double stress = 0, strain = 0;
  std::optional<double> strain_at_half;  // first strain after the peak where |stress| <= 0.5 |peak|
                                         // (linear interpolation between the two samples around it)
  std::optional<double> ductility_D05;   // strain_at_half - peak strain (docs/model.md 2 "D0.5")
};

// Throws RunError on an empty curve or when the sizes differ.
PeakResult find_peak(const std::vector<double>& strain, const std::vector<double>& stress);

struct FractureEnergy {
  double energy = 0;        // J/m^2: post-peak work per unit cross-section
  double end_stress = 0;    // the last sample's stress, a fraction of the peak: the tail beyond is not counted
};

// The tensile fracture energy G_F from a tension curve (stress and strain positive in tension): the
// work of the stress on the crack opening w = L (strain - stress / E) after the peak (trapezoids),
// L the gauge length and E the elastic modulus (Hillerborg et al. 1976, Cem. Concr. Res. 6:773). The
// bulk unloads elastically as the crack opens, so strain - stress / E is the inelastic (crack) part
// of the strain: the elastic energy the bulk gives back is not counted twice. Throws RunError when
// the sizes differ, the curve is empty or E <= 0.
FractureEnergy fracture_energy(const std::vector<double>& strain, const std::vector<double>& stress, double young_modulus,
                               double gauge_length);

}  // namespace cdem
