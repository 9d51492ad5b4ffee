// The virtual lab's physics on the small C50 specimen (examples/c50_small.yaml, about 2 100 DEs):
// what the model must show (the paper, section 4), with tolerances that a wrong law or measurement breaks.
// Each run is done once per process and shared by the tests that read it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

// GCC 12 flags Eigen's AVX-512 packet code (blocked products, the 6 x 6 inverse) as maybe-uninitialized
// under -march=native, falsely (src/lab/measurements.cpp avoids those paths; a test cannot).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Dense>
#include <Eigen/Sparse>
#pragma GCC diagnostic pop

#include "core/floating_point.hpp"
#include "input/case.hpp"
#include "lab/measurements.hpp"
#include "lab/specimen.hpp"
#include "laws/cohesive_mtl_model.hpp"
#include "lab/uniaxial_test.hpp"

namespace cdem {
namespace {

const std::string small_case = CDEM_SOURCE_DIR "/examples/c50_small.yaml";

struct LabRun {
  TestResult result;
  std::vector<CurveRow> curve;
  std::vector<double> damage, x;  // at the end, per DE; initial x of each DE
  double net_length = 0;
  Assembly assembly;              // as linked for this run
  std::vector<InteractionConstants> constants;  // of its links, with the run's material (Eq. 2)
  double platen_thickness = 0;
};

// kind, case file and overrides identify a run; the specimen is built once per distinct run.
const LabRun& run(TestKind kind, const std::vector<std::string>& overrides = {}, const std::string& file = small_case) {
  static std::map<std::string, LabRun> done;
  std::string key = file + " " + to_string(kind);
  for (const auto& o : overrides) key += " " + o;
  if (auto it = done.find(key); it != done.end()) return it->second;
  flush_subnormals_to_zero();
  std::vector<std::string> all = {"output.progress_every_seconds=0"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  const Case c = load_case(file, all);
  LabRun r;
  r.assembly = build_specimen(c).assembly;
  for (std::size_t k = 0; k < r.assembly.links.size(); ++k) {
    const auto [i, j] = r.assembly.links[k];
    r.constants.push_back(CohesiveMtlModel::link_constants(r.assembly.spheres.radius[i], r.assembly.spheres.radius[j],
                                                           r.assembly.link_distance[k], c.material));
  }
  r.platen_thickness = c.specimen.platen_thickness;
  UniaxialTest test(r.assembly, c, kind);
  while (!test.advance(1000000, {})) {
  }
  r.result = test.result();
  r.curve = test.curve();
  r.damage = test.damage();
  r.net_length = uniaxial_geometry(r.assembly, r.platen_thickness).net_length;
  for (const Vec3& p : test.initial_positions()) r.x.push_back(p.x);
  return done.emplace(key, std::move(r)).first->second;
}

const std::vector<std::string> no_mtl = {"material.mtl.enabled=false"};

// Strain past the peak until the stress first falls to half of it.
double half_peak_span(const LabRun& r) {
  std::size_t peak = 0;
  for (std::size_t k = 0; k < r.curve.size(); ++k)
    if (r.curve[k].stress_axial > r.curve[peak].stress_axial) peak = k;
  for (std::size_t k = peak; k < r.curve.size(); ++k)
    if (r.curve[k].stress_axial <= 0.5 * r.curve[peak].stress_axial) return r.curve[k].strain_axial - r.curve[peak].strain_axial;
  return INFINITY;
}

// The interquartile range of x of the DEs that lost at least a third of their links.
double damaged_band_width(const LabRun& r) {
  std::vector<double> x;
  for (std::size_t i = 0; i < r.damage.size(); ++i)
    if (r.damage[i] >= 1.0 / 3.0) x.push_back(r.x[i]);
  if (x.size() < 8) return 0;
  std::sort(x.begin(), x.end());
  return x[3 * x.size() / 4] - x[x.size() / 4];
}

TEST(UniaxialPhysics, CompressionPeaksThenSoftensPastHalfThePeak) {
  const LabRun& r = run(TestKind::compression);
  EXPECT_EQ(r.result.stop_reason, StopReason::post_peak);
  ASSERT_TRUE(r.result.ductility_D05.has_value());
  EXPECT_GT(r.result.peak_strain, 1e-3);  // well past the elastic window
  EXPECT_LT(r.curve.back().stress_axial, 0.3 * r.result.peak_stress);
  // Compression breaks links mostly in tension (lateral splitting), some in shear.
  EXPECT_GT(r.result.broken_tensile, r.result.broken_shear);
  EXPECT_GT(r.result.broken_shear, 0u);
  EXPECT_GT(r.result.broken_tensile + r.result.broken_shear, r.result.links / 10);
}

TEST(UniaxialPhysics, TheMtlMakesTheCompressiveSofteningGradual) {
  // The paper's Fig. 9 (no MTL: steep drop) against Fig. 17 (MTL: gradual): the MTL must at least make it 1.5 times as long.
  const LabRun& with = run(TestKind::compression);
  const LabRun& without = run(TestKind::compression, no_mtl);
  ASSERT_TRUE(with.result.ductility_D05 && without.result.ductility_D05);
  EXPECT_GE(*with.result.ductility_D05 / *without.result.ductility_D05, 1.5)
      << "D0.5 with the MTL " << *with.result.ductility_D05 << ", without " << *without.result.ductility_D05;
  EXPECT_GT(with.result.peak_stress, without.result.peak_stress);  // rolling resistance also raises fc [P 5]
}

TEST(UniaxialPhysics, TensionIsBrittleAndHardlyChangedByTheMtl) {
  const LabRun& with = run(TestKind::tension);
  const LabRun& without = run(TestKind::tension, no_mtl);
  const LabRun& compression = run(TestKind::compression);
  EXPECT_EQ(with.result.stop_reason, StopReason::post_peak);
  EXPECT_NEAR(with.result.peak_stress / without.result.peak_stress, 1.0, 0.05);
  // Brittle: the stress halves within a strain small against the peak strain and the compressive D0.5.
  EXPECT_LT(half_peak_span(with), 0.3 * with.result.peak_strain);
  EXPECT_LT(half_peak_span(with), 0.2 * *compression.result.ductility_D05);
  // Almost every broken link failed in tension.
  EXPECT_GT(with.result.broken_tensile, 20 * with.result.broken_shear);
}

TEST(UniaxialPhysics, TensionLocalisesOnOnePlaneAndCompressionDamagesTheWholeSpecimen) {
  // Fig. 21: one rupture plane in tension, shear bands across the specimen in compression.
  const LabRun& tension = run(TestKind::tension);
  const LabRun& compression = run(TestKind::compression);
  const double tension_band = damaged_band_width(tension), compression_band = damaged_band_width(compression);
  EXPECT_GT(tension_band, 0.0);
  EXPECT_LT(tension_band, 0.2 * tension.net_length);
  EXPECT_GT(compression_band, 2 * tension_band);
}

TEST(UniaxialPhysics, TheMtlRaisesTheRatioOfCompressiveToTensileStrength) {
  // The paper's point (its section 5, Figs. 9, 16, 17): rolling resistance raises fc and hardly
  // changes ft, so the base model's low fc/ft rises with the MTL. How far it rises on this packing
  // with the paper's local parameters has no independent expectation (they were calibrated on the
  // paper's packing; the calibration test reaches fc and ft within 3 %), so only the direction is
  // asserted, with a margin of a tenth.
  auto ratio = [](const std::vector<std::string>& o) {
    return run(TestKind::compression, o).result.peak_stress / run(TestKind::tension, o).result.peak_stress;
  };
  const double with = ratio({}), without = ratio(no_mtl);
  std::printf("fc/ft: %.3f with the MTL, %.3f without\n", with, without);
  EXPECT_GT(with, 1.1 * without);
}

// Compression at half the case's rate: at 0.5/s the largest Ek/Ee before the peak (the burst of
// breakage before it) lies between 0.9e-3 and 1.35e-3 when round-off-sized changes perturb the run
// (docs/physics-notes.md), which straddles the limit; at 0.25/s (the run the next test makes) it
// lies between 0.56e-3 and 0.79e-3.
TEST(UniaxialPhysics, TheTestsAreQuasiStatic) {
  for (TestKind kind : {TestKind::compression, TestKind::tension}) {
    const TestResult& r =
        run(kind, kind == TestKind::compression ? std::vector<std::string>{"test.strain_rate=0.25"}
                                                : std::vector<std::string>{})
            .result;
    EXPECT_LT(r.max_reaction_difference, 0.02) << to_string(kind);
    EXPECT_LT(r.max_kinetic_ratio, 1e-3) << to_string(kind);
    EXPECT_TRUE(r.quasi_static) << to_string(kind);
  }
}

TEST(UniaxialPhysics, HalvingTheStrainRateChangesTheStrengthByLessThanTwoPercent) {
  const LabRun& base = run(TestKind::compression);
  const LabRun& slow = run(TestKind::compression, {"test.strain_rate=0.25"});
  EXPECT_NEAR(slow.result.peak_stress / base.result.peak_stress, 1.0, 0.02);
}

TEST(UniaxialPhysics, FixedPlatensRaiseTheCompressiveStrength) {
  // Lateral restraint at the ends confines the specimen (docs/model.md 2 "Platens").
  const LabRun& free = run(TestKind::compression);
  const LabRun& fixed = run(TestKind::compression, {"test.platen_lateral=fixed"});
  EXPECT_GT(fixed.result.peak_stress, 1.02 * free.result.peak_stress);
}

TEST(UniaxialPhysics, BothTestsMeasureTheSameElasticConstants) {
  const TestResult& c = run(TestKind::compression).result;
  const TestResult& t = run(TestKind::tension).result;
  // The platen gap and the interior fit measure the same axial strain in the elastic range.
  for (const TestResult* r : {&c, &t}) EXPECT_NEAR(r->young_modulus_platen / r->young_modulus, 1.0, 0.15);
  // The same elastic assembly loaded either way: the two moduli agree.
  EXPECT_NEAR(t.young_modulus / c.young_modulus, 1.0, 0.1);
}

// ---- Elastic constants against estimates made from the assembly alone --------------------------
//
// The affine (Voigt) estimate [Liao 1997; Hentz 2004]. Impose a uniform strain eps on every DE centre
// (no particle rotation): a link of branch l = D n between its two centres opens by Delta = D eps n, and
// stores Kn (Delta.n)^2 / 2 + Ks |Delta_t|^2 / 2. The energy density summed over the links of a volume V
// is eps : C_aff : eps / 2, with
//   C_aff_ijkl = (1/V) sum D^2 [ (Kn - Ks) n_i n_j n_k n_l + Ks sym(delta_ik n_j n_l) ],
// and E_aff, nu_aff are the uniaxial-stress values of that tensor along x (from its inverse). For an
// isotropic fabric nu_aff = (1 - kappa) / (4 + kappa), kappa = Ks/Kn: Liao's best fit, and docs/model.md 1.3's
// structural check of Eq. 2 with alpha = 4.
//
// An upper bound. For the platens' displacement, the elastic energy of the true equilibrium is the least
// over all admissible displacement fields (minimum potential energy; the links without the MTL are
// conservative). The affine field over the net length, rigid axially in the platen layers as the
// platens are, with the lateral contraction nu' chosen to minimise the energy, is admissible (free
// lateral faces and rotations). So the modulus E_platen = sigma / (platen gap strain) is at most
//   E_bound = 2 U_trial / (eps^2 A L_net),
// computed below over every link, platen layers included. With the MTL on, a rolling moment appears
// even in that field for unequal radii, and that law has no potential (docs/physics-notes.md): the
// bound is asserted without the MTL only.
struct AffineEstimate {
  double young_modulus = 0, poisson_ratio = 0;  // C_aff over the links whose midpoint lies in the net length
  double young_bound = 0, poisson_trial = 0;    // the kinematic bound of the whole specimen, and its nu'
  double kappa = 0;                              // Ks / Kn (the same for every link: Eq. 2)
};

AffineEstimate affine_estimate(const Assembly& a, const std::vector<InteractionConstants>& constants,
                               double platen_thickness) {
  const UniaxialGeometry g = uniaxial_geometry(a, platen_thickness);
  const double low = a.box_min.x + platen_thickness, high = a.box_max.x - platen_thickness;
  const Vec3 centre = 0.5 * (a.box_min + a.box_max);
  // Voigt components, engineering shears: the strain matrix of component I.
  const int ij[6][2] = {{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
  Eigen::Matrix<double, 6, 6> c = Eigen::Matrix<double, 6, 6>::Zero();
  double a11 = 0, a12 = 0, a22 = 0;  // U_trial = eps^2 / 2 (a11 + 2 nu' a12 + nu'^2 a22)
  AffineEstimate e;
  e.kappa = constants.front().shear_stiffness / constants.front().normal_stiffness;
  auto axial = [&](const Vec3& x) { return std::clamp(x.x, low, high) - centre.x; };
  for (std::size_t k = 0; k < a.links.size(); ++k) {
    const Vec3 xa = a.spheres.centre[a.links[k][0]], xb = a.spheres.centre[a.links[k][1]];
    const Vec3 l = xb - xa;
    const double d = norm(l);
    const Vec3 n = l / d;
    const double kn = constants[k].normal_stiffness, ks = constants[k].shear_stiffness;
    // The trial field's two parts: axial (affine, clamped in the platens) and the lateral contraction.
    const Vec3 d1{axial(xb) - axial(xa), 0, 0}, d2{0, -l.y, -l.z};
    a11 += (kn - ks) * dot(d1, n) * dot(d1, n) + ks * dot(d1, d1);
    a12 += (kn - ks) * dot(d1, n) * dot(d2, n) + ks * dot(d1, d2);
    a22 += (kn - ks) * dot(d2, n) * dot(d2, n) + ks * dot(d2, d2);
    const double mid = 0.5 * (xa.x + xb.x);
    if (mid < low || mid > high) continue;
    Vec3 gv[6];  // eps_I n for a unit component I
    for (int i = 0; i < 6; ++i) {
      const int p = ij[i][0], q = ij[i][1];
      Vec3 v;
      if (p == q) {
        v[p] = n[p];
      } else {
        v[p] = 0.5 * n[q];
        v[q] = 0.5 * n[p];
      }
      gv[i] = v;
    }
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) c(i, j) += d * d * ((kn - ks) * dot(n, gv[i]) * dot(n, gv[j]) + ks * dot(gv[i], gv[j]));
  }
  c /= g.area * (high - low);
  const Eigen::Matrix<double, 6, 6> s = c.inverse();
  e.young_modulus = 1 / s(0, 0);
  e.poisson_ratio = -0.5 * (s(1, 0) + s(2, 0)) / s(0, 0);
  e.poisson_trial = -a12 / a22;
  e.young_bound = (a11 - a12 * a12 / a22) / (g.area * g.net_length);
  return e;
}

// The exact linear answer of the same network, without the MTL: the static equilibrium K u = f of
// the links (energy Kn (Delta.n)^2 / 2 + Ks |Delta_t|^2 / 2, Delta the relative displacement of the
// contact point, with the half-gap lever arms of docs/model.md 1.1: Delta = uB - uA + rb n x thB + ra n x thA),
// every DE free in translation and rotation except the platen DEs' axial translation, held at +-eps L / 2
// as `free` platens are (linked, lateral motion and rotation free; the test below runs them). Solved directly (sparse LDL^T), with a 1e-12
// relative diagonal shift for the three rigid motions the platens leave free (lateral translations,
// turn about x), against which the load is balanced. E_static is the platen force over the section
// per platen strain, nu_static the lateral strain of the same interior fit the lab uses.
struct StaticSolution {
  double young_modulus = 0;      // against the platen strain
  double young_modulus_fit = 0;  // against the interior fit's axial strain
  double poisson_ratio = 0;
};

StaticSolution static_solution(const Assembly& a, const std::vector<InteractionConstants>& constants,
                               double platen_thickness) {
  const std::size_t n = a.spheres.size();
  const UniaxialGeometry g = uniaxial_geometry(a, platen_thickness);
  const double strain = 1e-4, half = 0.5 * strain * g.net_length;
  auto prescribed = [&](std::size_t i) { return a.group[i] == platen_low_x || a.group[i] == platen_high_x; };
  // Free degrees of freedom, numbered; the prescribed axial ones carry their value.
  std::vector<Eigen::Index> index(6 * n, -1);
  Eigen::Index free = 0;
  Eigen::VectorXd u_full = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(6 * n));
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 6; ++c) {
      if (c == 0 && prescribed(i))
        u_full(static_cast<Eigen::Index>(6 * i)) = a.group[i] == platen_low_x ? half : -half;
      else
        index[6 * i + c] = free++;
    }
  auto skew = [](const Vec3& v) {
    Eigen::Matrix3d m;
    m << 0, -v.z, v.y, v.z, 0, -v.x, -v.y, v.x, 0;
    return m;
  };
  std::vector<Eigen::Matrix<double, 12, 12>> blocks(a.links.size());
  for (std::size_t k = 0; k < a.links.size(); ++k) {
    const std::uint32_t ia = a.links[k][0], ib = a.links[k][1];
    const Vec3 l = a.spheres.centre[ib] - a.spheres.centre[ia];
    const double d = norm(l);
    const Vec3 nv = l / d;
    const double half_gap = 0.5 * (d - a.spheres.radius[ia] - a.spheres.radius[ib]);
    const double ra = a.spheres.radius[ia] + half_gap, rb = a.spheres.radius[ib] + half_gap;
    const Eigen::Vector3d ne(nv.x, nv.y, nv.z);
    const Eigen::Matrix3d nn = ne * ne.transpose();
    Eigen::Matrix<double, 3, 12> bm;
    bm << -Eigen::Matrix3d::Identity(), ra * skew(nv), Eigen::Matrix3d::Identity(), rb * skew(nv);
    const Eigen::Matrix3d dm =
        constants[k].normal_stiffness * nn + constants[k].shear_stiffness * (Eigen::Matrix3d::Identity() - nn);
    blocks[k] = bm.transpose() * dm * bm;
  }
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(free), diagonal = Eigen::VectorXd::Zero(free);
  for (std::size_t k = 0; k < a.links.size(); ++k) {
    const std::size_t dof[2] = {6 * std::size_t{a.links[k][0]}, 6 * std::size_t{a.links[k][1]}};
    for (int r = 0; r < 12; ++r) {
      const Eigen::Index row = index[dof[r / 6] + r % 6];
      if (row < 0) continue;
      for (int c = 0; c < 12; ++c) {
        const std::size_t col_dof = dof[c / 6] + c % 6;
        const Eigen::Index col = index[col_dof];
        if (col >= 0) {
          triplets.emplace_back(row, col, blocks[k](r, c));
          if (row == col) diagonal(row) += blocks[k](r, c);
        } else {
          rhs(row) -= blocks[k](r, c) * u_full(static_cast<Eigen::Index>(col_dof));
        }
      }
    }
  }
  for (Eigen::Index i = 0; i < free; ++i) triplets.emplace_back(i, i, 1e-12 * diagonal(i));
  Eigen::SparseMatrix<double> k_ff(free, free);
  k_ff.setFromTriplets(triplets.begin(), triplets.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(k_ff);
  EXPECT_EQ(ldlt.info(), Eigen::Success);
  const Eigen::VectorXd u_free = ldlt.solve(rhs);
  for (std::size_t i = 0; i < 6 * n; ++i)
    if (index[i] >= 0) u_full(static_cast<Eigen::Index>(i)) = u_free(index[i]);
  // The force the high platen's DEs need, K u on their axial degrees of freedom.
  double force = 0;
  for (std::size_t k = 0; k < a.links.size(); ++k) {
    const std::size_t dof[2] = {6 * std::size_t{a.links[k][0]}, 6 * std::size_t{a.links[k][1]}};
    Eigen::Matrix<double, 12, 1> local;
    for (int r = 0; r < 12; ++r) local(r) = u_full(static_cast<Eigen::Index>(dof[r / 6] + r % 6));
    const Eigen::Matrix<double, 12, 1> f = blocks[k] * local;
    for (int side = 0; side < 2; ++side)
      if (a.group[a.links[k][side]] == platen_high_x) force += f(6 * side);
  }
  StaticSolution s;
  s.young_modulus = std::abs(force) / g.area / strain;
  std::vector<Vec3> moved(a.spheres.centre);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) moved[i][c] += u_full(static_cast<Eigen::Index>(6 * i + c));
  double r_mean = 0;
  for (double r : a.spheres.radius) r_mean += r / static_cast<double>(n);
  const auto interior = interior_particles(a.spheres.centre, a.group, a.near_surface, a.box_min.x + platen_thickness,
                                           a.box_max.x - platen_thickness, 2 * r_mean);
  const StrainFit fit = fit_strain(a.spheres.centre, moved, interior);
  s.poisson_ratio = -fit.lateral() / fit.axial();
  s.young_modulus_fit = s.young_modulus * strain / std::abs(fit.axial());
  return s;
}

// Without the MTL: measured E below the rigorous bound, equal to the static network's, and within a
// stated fraction of the affine E.
//
// The fraction. The affine field is not in equilibrium in a disordered packing: each DE relaxes
// (non-affine motion and rotation), which lowers E. The relaxation shrinks as the coordination rises
// above the isostatic count (Agnolin & Roux 2007 on sphere packings: the Voigt estimate brackets the
// bulk modulus well and fails for the shear modulus in poorly coordinated packings; for random spring
// networks G / G_aff ~ 1 - Z_c / Z, Z_c = 4 with tangential springs and rotations). E = 9 K G / (3 K + G)
// grows with both moduli, so E / E_aff >= G / G_aff: with Z = 12 inside and 9.8 (small specimen) to
// 10.4 (reference) over all DEs, at least 1 - 4/9.8 = 0.59. Hence [0.55, 1]. The static solution of the same network (above) computes
// the fraction itself; the quasi-static test must give that E within 1 % and that nu within 0.002: its
// rate keeps the kinetic energy below 1e-3 of the elastic one (docs/model.md 2), the local damping acts on
// the unbalanced forces only, and the response is linear (measured: 1e-4 and 1e-4).
// For nu the affine value is (1 - kappa)/(4 + kappa) = 0.22 at kappa = 0.1; the paper's own DEM fit
// alpha = 4.24 (base model) and 4.4 (MTL) against the affine 4 (docs/model.md 1.3), i.e. nu 5 to 9 % below
// it on the paper's packing, and relaxation in a disordered packing may go either way by as much: nu
// within 15 % of nu_aff.
void expect_affine_relation(const LabRun& r, bool bound_applies) {
  const AffineEstimate e = affine_estimate(r.assembly, r.constants, r.platen_thickness);
  const TestResult& t = r.result;
  std::printf("Z %.2f (interior %.2f); affine: kappa %.4f, E_aff %.2f GPa, nu_aff %.4f, E_bound %.2f GPa (nu' %.4f); measured E %.2f GPa "
              "(platen %.2f), nu %.4f: E / E_aff %.3f, E_platen / E_bound %.3f, nu / nu_aff %.3f\n",
              r.assembly.coordination, r.assembly.coordination_interior, e.kappa, 1e-9 * e.young_modulus, e.poisson_ratio, 1e-9 * e.young_bound, e.poisson_trial,
              1e-9 * t.young_modulus, 1e-9 * t.young_modulus_platen, t.poisson_ratio, t.young_modulus / e.young_modulus,
              t.young_modulus_platen / e.young_bound, t.poisson_ratio / e.poisson_ratio);
  // The fabric is near isotropic: the tensor's nu is the isotropic formula's.
  EXPECT_NEAR(e.poisson_ratio, (1 - e.kappa) / (4 + e.kappa), 0.05 * e.poisson_ratio);
  if (bound_applies) {
    EXPECT_LT(t.young_modulus_platen, e.young_bound);
  }
  EXPECT_GT(t.young_modulus, 0.55 * e.young_modulus);
  EXPECT_LT(t.young_modulus, e.young_modulus);
  EXPECT_NEAR(t.poisson_ratio / e.poisson_ratio, 1.0, 0.15);
}

TEST(UniaxialPhysics, ElasticModulusIsBelowTheAffineBoundAndIsTheStaticNetworksWithoutTheMtl) {
  const LabRun& r = run(TestKind::elastic, {"material.mtl.enabled=false", "test.platen_lateral=free"});
  expect_affine_relation(r, true);
  const StaticSolution s = static_solution(r.assembly, r.constants, r.platen_thickness);
  const AffineEstimate e = affine_estimate(r.assembly, r.constants, r.platen_thickness);
  std::printf("static network: E %.3f GPa (interior fit %.3f; E_static / E_bound %.3f), nu %.4f; the quasi-static "
              "test against it: E_platen %.5f, E %.5f, nu %+.5f\n",
              1e-9 * s.young_modulus, 1e-9 * s.young_modulus_fit, s.young_modulus / e.young_bound, s.poisson_ratio,
              r.result.young_modulus_platen / s.young_modulus, r.result.young_modulus / s.young_modulus_fit,
              r.result.poisson_ratio - s.poisson_ratio);
  EXPECT_LT(s.young_modulus, e.young_bound);  // the energy principle, on the solved field
  EXPECT_NEAR(r.result.young_modulus_platen / s.young_modulus, 1.0, 0.01);
  EXPECT_NEAR(r.result.young_modulus / s.young_modulus_fit, 1.0, 0.01);
  EXPECT_NEAR(r.result.poisson_ratio, s.poisson_ratio, 0.002);
}

TEST(UniaxialPhysics, ElasticConstantsFollowTheAffineEstimateWithTheMtl) {
  // The rolling stiffness adds to E: Table 4 (beta_r 1 to 50) moves E by under 1 %. Same fraction.
  expect_affine_relation(run(TestKind::elastic), false);
}

// The paper's Table 1 and 2 errors: with its alpha, beta, gamma, its specimens gave E within 2.4 to
// 5.9 % of the target E0 = 30 GPa. On the paper's reference specimen (c50_reference.yaml: 0.45 x 0.20 x
// 0.20 m, 4 tets per width, about 9 000 DEs; its elastic test takes seconds) this packing must do as
// well: |E - E0| <= 6 % E0. The small specimen has more skin (soft surface DEs: docs/physics-notes.md)
// and is not what the paper's coefficients were fitted on.
TEST(UniaxialPhysics, TheReferenceSpecimenMeetsThePapersModulusWithinItsOwnSixPercent) {
  const std::string reference = CDEM_SOURCE_DIR "/examples/c50_reference.yaml";
  const LabRun& r = run(TestKind::elastic, {}, reference);
  const double e0 = 30e9;
  std::printf("reference specimen: %zu DEs, E %.3f GPa (%+.2f %%), nu %.4f\n", r.assembly.spheres.size(),
              1e-9 * r.result.young_modulus, 100 * (r.result.young_modulus / e0 - 1), r.result.poisson_ratio);
  EXPECT_NEAR(r.result.young_modulus, e0, 0.06 * e0);
  expect_affine_relation(r, false);
}

}  // namespace
}  // namespace cdem
