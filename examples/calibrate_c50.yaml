# Calibration of C50 (Omar & Daudeville 2026, Table 3; D0.5 from Table 6) on the reference prism
# 0.45 x 0.20 x 0.20 m, 4 tetrahedra per width: alpha, beta, gamma and the input E, nu of Eq. 2, then
# T and zeta (ft and the fracture energy, fib Model Code 2010 estimate), C0 (fc) and eta (D0.5).
# It starts from the paper's Table 5 parameters.
#   build/cdem calibrate examples/calibrate_c50.yaml -o out/calibrate_c50 --threads 2
specimen:
  shape: box
  size: [0.45, 0.20, 0.20]
  tets_per_width: 4
  mesh_jitter: 0.15             # the defaults, written out so that the calibrated case keeps them
  skin: linked
material:
  young_modulus: 30e9
  poisson_ratio: 0.20
  density: 2400
  tension_cutoff: 3.65e6
  cohesion: 14e6
  softening: 13
  friction_angle_cohesive: 30
  friction_angle_contact: 30
  mtl: {enabled: true, beta_r: 5, eta: 5}
test:
  strain_rate: 0.5             # compression, 1/s
  strain_rate_tension: 0.05
  platen_lateral: frictionless # the default, written out (so is the packing above)
  stop: {post_peak_stress_ratio: 0.3, post_peak_stress_ratio_tension: 0.1, max_strain: 0.01}
targets:
  young_modulus: 30e9
  poisson_ratio: 0.20
  compressive_strength: 67e6
  tensile_strength: 4.7e6
  ductility_D05: 1.45e-3
calibration:
  stages: [elastic, strength, ductility]
  tolerance: {young_modulus: 0.01, poisson_ratio: 0.01, compressive_strength: 0.01, tensile_strength: 0.01,
              fracture_energy: 0.10, ductility_D05: 0.10}
  max_runs: 60
solver:
  local_damping: 0.2
