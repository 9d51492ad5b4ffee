# R30A7 dry calibrated on the reference prism (0.45 x 0.20 x 0.20 m, 4 tets per width, the default jittered grid,
# linked skin and frictionless platens), over the packings of the seeds 1, 2, 3 (their mean fitted), with the local
# parameters identified by cdem calibrate for the Table 3 targets (fc 42, ft 3.8 MPa, E 26 GPa, nu 0.16), the fib
# Model Code 2010 fracture energy and the Table 6 D0.5 (1.56e-3). Regenerate it (the search started from an
# earlier calibration's T, zeta, C0 and eta, given with --set; from the paper's values it takes longer):
#   build/cdem calibrate examples/calibrate_r30a7_dry.yaml -o out/calibrate_r30a7_dry --threads 2 \
#     --set material.tension_cutoff=1.861e6 --set material.softening=7.099 --set material.cohesion=8.579e6 \
#     --set material.mtl.eta=24.79
#   then copy out/calibrate_r30a7_dry/calibrated.yaml here (and put this header back)
# (21 parameter sets, 14 on seed 1 then 7 on the three, 2026-12-22). Means over seeds 1-3 and their sd:
# E 26.00 GPa (sd 0.5 %), nu 0.1604 (0.5 %), fc 41.93 MPa (0.3 %), ft 3.799 MPa (1.3 %), G_F 150 J/m2 (6.1 %),
# D0.5 1.66e-3 (4.7 %). This run is seed 1 (--set specimen.seed=N for another packing).
# Run: build/cdem run examples/r30a7_dry_calibrated.yaml -o out/r30a7_dry_calibrated
specimen:
  shape: box
  size: [0.45, 0.20, 0.20]
  tets_per_width: 4
  mesh_jitter: 0.15
  skin: linked
material:
  young_modulus: 25792734473.726776
  poisson_ratio: 0.16312492204774681
  density: 2400
  micro_macro:
    alpha: 3.8161487921428159
    beta: 3.0518794789893327
    gamma: 4.9161778175705155
  tension_cutoff: 1863181.4373098994
  cohesion: 8579000
  softening: 7.0990000000000002
  friction_angle_cohesive: 30
  friction_angle_contact: 30
  mtl:
    enabled: true
    beta_r: 5
    eta: 24.789999999999999
    frame: carried
  model: cohesive_mtl
test:
  strain_rate: 0.5
  strain_rate_tension: 0.05
  platen_lateral: frictionless
  stop: {post_peak_stress_ratio: 0.3, post_peak_stress_ratio_tension: 0.1, max_strain: 0.01}
  type: [elastic, compression, tension]
targets:
  young_modulus: 26e9
  poisson_ratio: 0.16
  compressive_strength: 42e6
  tensile_strength: 3.8e6
  ductility_D05: 1.56e-3
calibration:
  stages: [elastic, strength, ductility]
  tolerance: {young_modulus: 0.01, poisson_ratio: 0.01, compressive_strength: 0.01, tensile_strength: 0.01, fracture_energy: 0.10, ductility_D05: 0.10}
  max_runs: 60
solver:
  local_damping: 0.2
