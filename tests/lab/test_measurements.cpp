// The lab's measurements (docs/model.md 2 "Strain", "D0.5"): the least-squares strain of the DE
// displacements, E and nu from the linear part of a curve, the peak and D0.5.
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "lab/measurements.hpp"

namespace cdem {
namespace {

using Matrix = std::array<std::array<double, 3>, 3>;

Vec3 times(const Matrix& g, const Vec3& x) {
  Vec3 y;
  for (int i = 0; i < 3; ++i) y[i] = g[i][0] * x.x + g[i][1] * x.y + g[i][2] * x.z;
  return y;
}

// Points spread over a 0.45 x 0.20 x 0.20 m prism, like the paper's specimen.
std::vector<Vec3> random_cloud(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x(n);
  for (Vec3& p : x) p = {0.45 * u(rng), 0.2 * u(rng), 0.2 * u(rng)};
  return x;
}

std::vector<Vec3> moved(const std::vector<Vec3>& x, const Vec3& u0, const Matrix& g) {
  std::vector<Vec3> y;
  for (const Vec3& p : x) y.push_back(p + u0 + times(g, p));
  return y;
}

// A displacement gradient with every entry distinct, so a transposed or unsymmetrised result shows.
const Matrix gradient = {{{-2.0e-3, 3.0e-4, -7.0e-4}, {1.1e-3, 4.0e-4, 2.0e-4}, {-5.0e-4, 9.0e-4, 6.0e-4}}};
const Vec3 translation{1.0e-3, -2.0e-3, 5.0e-4};

void expect_symmetric_part(const StrainFit& fit, const Matrix& g, double tolerance) {
  const std::array<double, 6> expected = {g[0][0], g[1][1], g[2][2], 0.5 * (g[1][2] + g[2][1]),
                                          0.5 * (g[0][2] + g[2][0]), 0.5 * (g[0][1] + g[1][0])};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(fit.strain[k], expected[k], tolerance) << "component " << k;
}

TEST(MeasureStrain, RecoversAnAffineFieldAndReturnsItsSymmetricPart) {
  const std::vector<Vec3> x = random_cloud(300, 7);
  const StrainFit fit = fit_strain(x, moved(x, translation, gradient), std::vector<std::uint8_t>(x.size(), 1));
  EXPECT_EQ(fit.particles, 300u);
  expect_symmetric_part(fit, gradient, 1e-12 * 2.0e-3);
  EXPECT_NEAR(fit.axial(), -2.0e-3, 1e-15);
  EXPECT_NEAR(fit.lateral(), 0.5 * (4.0e-4 + 6.0e-4), 1e-15);
  Vec3 mean;
  for (const Vec3& p : x) mean += p;
  const Vec3 u_mean = translation + times(gradient, mean / 300.0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(fit.mean_displacement[i], u_mean[i], 1e-15);
}

TEST(MeasureStrain, SmallRigidRotationGivesNoStrain) {
  // sym(R - I) = (1 - cos theta) K^2 with |K^2_ij| <= 1: the strain is O(theta^2) while G is O(theta).
  const double theta = 1.0e-3;
  const Vec3 n = Vec3(1, 2, 3) / std::sqrt(14.0);
  const Matrix k = {{{0, -n.z, n.y}, {n.z, 0, -n.x}, {-n.y, n.x, 0}}};
  Matrix r_minus_i;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double k2 = 0;
      for (int m = 0; m < 3; ++m) k2 += k[i][m] * k[m][j];
      r_minus_i[i][j] = std::sin(theta) * k[i][j] + (1 - std::cos(theta)) * k2;  // Rodrigues
    }
  const std::vector<Vec3> x = random_cloud(200, 11);
  const StrainFit fit = fit_strain(x, moved(x, {0.01, 0.02, -0.03}, r_minus_i), std::vector<std::uint8_t>(x.size(), 1));
  for (int c = 0; c < 6; ++c) EXPECT_LE(std::abs(fit.strain[c]), 0.5 * theta * theta * (1 + 1e-6)) << "component " << c;
  EXPECT_GT(std::abs(fit.strain[0]), 0.1 * theta * theta);  // the second-order term is there, not lost
}

TEST(MeasureStrain, IgnoresOutliersOutsideTheSelection) {
  const std::vector<Vec3> x = random_cloud(250, 3);
  std::vector<Vec3> y = moved(x, translation, gradient);
  std::vector<std::uint8_t> selected(x.size(), 1);
  for (std::size_t i = 0; i < x.size(); i += 10) {
    y[i] += Vec3(0.05, -0.03, 0.02);  // a platen DE or a loose surface DE
    selected[i] = 0;
  }
  const StrainFit fit = fit_strain(x, y, selected);
  EXPECT_EQ(fit.particles, 225u);
  expect_symmetric_part(fit, gradient, 1e-12 * 2.0e-3);
  // The same outliers inside the selection spoil the fit: the selection is what protects it.
  const StrainFit spoilt = fit_strain(x, y, std::vector<std::uint8_t>(x.size(), 1));
  EXPECT_GT(std::abs(spoilt.strain[0] - gradient[0][0]) + std::abs(spoilt.strain[5] - 0.5 * (3.0e-4 + 1.1e-3)), 1e-5);
}

TEST(MeasureStrain, RefusesTooFewOrCoplanarDEs) {
  const std::vector<Vec3> x = random_cloud(20, 5);
  const std::vector<Vec3> y = moved(x, translation, gradient);
  std::vector<std::uint8_t> three(x.size(), 0);
  three[0] = three[5] = three[9] = 1;
  EXPECT_THROW(fit_strain(x, y, three), RunError);
  std::vector<Vec3> flat = x;
  for (Vec3& p : flat) p.z = 0.1;  // every DE in the plane z = 0.1
  EXPECT_THROW(fit_strain(flat, moved(flat, translation, gradient), std::vector<std::uint8_t>(x.size(), 1)),
               RunError);
  EXPECT_THROW(fit_strain(x, std::vector<Vec3>(19), std::vector<std::uint8_t>(x.size(), 1)), RunError);
}

TEST(MeasureInterior, ExcludesPlatensSurfaceFlagsAndTheMargin) {
  // Platen layers 0.025 m thick on a 0.45 m specimen; margin 0.01 m from their inner faces.
  const double low = 0.025, high = 0.425, margin = 0.01;
  const std::vector<Vec3> x = {{0.20, 0.1, 0.1}, {0.20, 0.1, 0.1}, {0.20, 0.1, 0.1}, {0.20, 0.1, 0.1},
                               {0.030, 0.1, 0.1}, {0.040, 0.1, 0.1}, {0.410, 0.1, 0.1}, {0.420, 0.1, 0.1},
                               {0.010, 0.1, 0.1}, {0.440, 0.1, 0.1}};
  const std::vector<std::uint8_t> group = {0, 1, 2, 0, 0, 0, 0, 0, 0, 0};
  const std::vector<bool> near_surface = {false, false, false, true, false, false, false, false, false, false};
  const std::vector<std::uint8_t> expected = {1, 0, 0, 0, 0, 1, 1, 0, 0, 0};
  EXPECT_EQ(interior_particles(x, group, near_surface, low, high, margin), expected);
  std::vector<std::uint8_t> unflagged = expected;
  unflagged[3] = 1;
  EXPECT_EQ(interior_particles(x, group, {}, low, high, margin), unflagged);  // empty: no DE flagged
  EXPECT_THROW(interior_particles(x, {0, 0}, {}, low, high, margin), RunError);
}

// A curve sampled every 2e-5 of strain: linear (E) to 0.6 fc at e1, a parabola tangent to it up to
// the peak fc at ep (sample 100), then a linear softening to 0.05 fc, which crosses the elastic
// window again; lateral = -nu axial.
struct Curve {
  std::vector<double> axial, lateral, stress;
};
constexpr double E = 28e9, fc = 40e6, nu = 0.2;
constexpr double e1 = 0.6 * fc / E;        // end of the linear part
constexpr double ep = e1 + 2 * 0.4 * fc / E;  // the peak: 2e-3

Curve bilinear_curve(double sign = 1) {
  Curve c;
  for (int i = 0; i <= 200; ++i) {
    const double e = 2e-5 * i;
    double s;
    if (e <= e1) {
      s = E * e;
    } else if (e <= ep) {
      const double t = (e - e1) / (ep - e1);  // slope E at t = 0, zero at the peak t = 1
      s = 0.6 * fc + 0.4 * fc * (1 - (1 - t) * (1 - t));
    } else {
      s = std::max(0.05 * fc, fc - E * (e - ep));
    }
    c.axial.push_back(sign * e);
    c.lateral.push_back(-nu * sign * e);
    c.stress.push_back(sign * s);
  }
  return c;
}

std::size_t points_within(const Curve& c, double low, double high) {  // before the peak at ep
  std::size_t n = 0;
  for (std::size_t i = 0; i < c.stress.size(); ++i)
    n += std::abs(c.axial[i]) < ep - 1e-6 && std::abs(c.stress[i]) >= low * fc && std::abs(c.stress[i]) <= high * fc;
  return n;
}

TEST(MeasureElastic, RecoversEAndNuOfABilinearCurveForBothSigns) {
  for (double sign : {1.0, -1.0}) {
    const Curve c = bilinear_curve(sign);
    const ElasticFit fit = fit_elastic(c.axial, c.lateral, c.stress);
    EXPECT_NEAR(fit.young_modulus, E, 1e-9 * E) << sign;
    EXPECT_NEAR(fit.poisson_ratio, nu, 1e-9) << sign;
    EXPECT_DOUBLE_EQ(fit.stress_low, 0.1 * fc);
    EXPECT_DOUBLE_EQ(fit.stress_high, 0.4 * fc);
    EXPECT_EQ(fit.points, points_within(c, 0.1, 0.4));
    EXPECT_GE(fit.points, 10u);
  }
}

TEST(MeasureElastic, HonoursTheWindow) {
  const Curve c = bilinear_curve();
  const ElasticFit inside = fit_elastic(c.axial, c.lateral, c.stress, 0.3, 0.55);
  EXPECT_NEAR(inside.young_modulus, E, 1e-9 * E);
  EXPECT_EQ(inside.points, points_within(c, 0.3, 0.55));
  // A window reaching into the curved part gives a lower secant-like slope.
  const ElasticFit curved = fit_elastic(c.axial, c.lateral, c.stress, 0.1, 0.95);
  EXPECT_EQ(curved.points, points_within(c, 0.1, 0.95));
  EXPECT_LT(curved.young_modulus, 0.97 * E);
  EXPECT_NEAR(curved.poisson_ratio, nu, 1e-9);  // lateral stays proportional to axial
}

Curve every(const Curve& c, std::size_t stride) {  // a coarser output interval
  Curve out;
  for (std::size_t i = 0; i < c.stress.size(); i += stride) {
    out.axial.push_back(c.axial[i]);
    out.lateral.push_back(c.lateral[i]);
    out.stress.push_back(c.stress[i]);
  }
  return out;
}

TEST(MeasureElastic, RefusesTooFewPointsInTheWindow) {
  // Every 1.4e-4 of strain: 3 points within [0.1, 0.4] fc, enough; every 2e-4: 2 points.
  const Curve three = every(bilinear_curve(), 7), two = every(bilinear_curve(), 10);
  EXPECT_EQ(fit_elastic(three.axial, three.lateral, three.stress).points, 3u);
  EXPECT_NEAR(fit_elastic(three.axial, three.lateral, three.stress).young_modulus, E, 1e-9 * E);
  try {
    fit_elastic(two.axial, two.lateral, two.stress);
    ADD_FAILURE() << "expected a RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("output interval"), std::string::npos) << e.what();
  }
  // A curve that starts at its peak has only post-peak points in the window: none may be used.
  EXPECT_THROW(fit_elastic({0, 1e-4, 2e-4, 3e-4, 4e-4, 5e-4}, {0, 0, 0, 0, 0, 0}, {40e6, 30e6, 15e6, 12e6, 10e6, 5e6}),
               RunError);
}

TEST(MeasurePeak, InterpolatesD05OnALinearPostPeakBranch) {
  // Linear rise to fc at e = 1.5e-3 (sample 15), then stress = fc - S (e - 1.5e-3): the half-stress
  // crossing at 1.5e-3 + 0.5 fc / S lies between two samples.
  const double slope = 17.0e9, peak_strain = 1.5e-3;
  std::vector<double> strain, stress;
  for (int i = 0; i <= 35; ++i) {
    const double e = 1e-4 * i;
    strain.push_back(e);
    stress.push_back(e <= peak_strain ? fc * e / peak_strain : fc - slope * (e - peak_strain));
  }
  const PeakResult p = find_peak(strain, stress);
  EXPECT_EQ(p.index, 15u);
  EXPECT_DOUBLE_EQ(p.stress, fc);
  EXPECT_DOUBLE_EQ(p.strain, peak_strain);
  ASSERT_TRUE(p.strain_at_half.has_value());
  ASSERT_TRUE(p.ductility_D05.has_value());
  EXPECT_NEAR(*p.strain_at_half, peak_strain + 0.5 * fc / slope, 1e-15);
  EXPECT_NEAR(*p.ductility_D05, 0.5 * fc / slope, 1e-15);
}

TEST(MeasurePeak, NoD05WhenTheCurveNeverFallsToHalf) {
  const std::vector<double> strain = {0, 1e-3, 2e-3, 3e-3, 4e-3};
  const std::vector<double> stress = {0, 30e6, 40e6, 30e6, 20.5e6};  // ends just above 0.5 x 40 MPa
  const PeakResult p = find_peak(strain, stress);
  EXPECT_EQ(p.index, 2u);
  EXPECT_FALSE(p.strain_at_half.has_value());
  EXPECT_FALSE(p.ductility_D05.has_value());
}

TEST(MeasurePeak, RefusesAnEmptyOrMismatchedCurve) {
  EXPECT_THROW(find_peak({}, {}), RunError);
  EXPECT_THROW(find_peak({0, 1e-3}, {0}), RunError);
}

// A linear softening law in the crack opening, sigma = ft (1 - w / wc), on a bar of length L whose
// bulk unloads along E: G_F = ft wc / 2 whatever L, also when the curve snaps back (strain falling).
TEST(MeasureFractureEnergy, LinearSofteningGivesHalfTheStrengthTimesTheCriticalOpening) {
  const double E = 30e9, ft = 4e6, wc = 50e-6;
  for (double L : {0.1, 0.4, 5.0}) {  // at 5 m the elastic unloading outruns the opening: snap-back
    std::vector<double> strain, stress;
    for (int k = 0; k <= 20; ++k) {
      stress.push_back(ft * k / 20.0);
      strain.push_back(stress.back() / E);
    }
    for (int k = 1; k <= 40; ++k) {
      const double w = wc * k / 40.0, s = ft * (1 - w / wc);
      stress.push_back(s);
      strain.push_back(s / E + w / L);
    }
    const FractureEnergy g = fracture_energy(strain, stress, E, L);
    EXPECT_NEAR(g.energy, 0.5 * ft * wc, 1e-9 * ft * wc) << "L = " << L;
    EXPECT_EQ(g.end_stress, 0.0);
  }
  EXPECT_THROW(fracture_energy({0, 1e-4}, {0, 1e6}, 0, 0.4), RunError);
}

}  // namespace
}  // namespace cdem

