# C50 calibrated on the reference prism (0.45 x 0.20 x 0.20 m, 4 tets per width, the default jittered grid,
# linked skin and frictionless platens), over the packings of the seeds 1, 2, 3 (calibration.seeds: their mean
# fitted), with the local parameters identified by cdem calibrate for the Table 3 targets (fc 67, ft 4.7 MPa,
# E 30 GPa, nu 0.2), the fib Model Code 2010 fracture energy and the Table 6 D0.5 (1.45e-3). The main job runs it.
# Regenerate it (the search started from an earlier calibration's T, zeta, C0 and eta, given with --set):
#   build/cdem calibrate examples/calibrate_c50.yaml -o out/calibrate_c50 --threads 2 \
#     --set material.tension_cutoff=3.555e6 --set material.softening=4.338 --set material.cohesion=19.17e6 \
#     --set material.mtl.eta=11.44
#   then copy out/calibrate_c50/calibrated.yaml here (and put this header back)
# (40 parameter sets, 27 on seed 1 then 13 on the three, 2026-12-22). Means over seeds 1-3 and their sd:
# E 30.00 GPa (sd 0.4 %), nu 0.2007 (0.5 %), fc 67.55 MPa (0.9 %), ft 4.704 MPa (1.9 %), G_F 146 J/m2 (14 %),
# D0.5 1.50e-3 (10.7 %). This run is seed 1 (--set specimen.seed=N for another packing).
# Run: build/cdem run examples/c50_calibrated.yaml -o out/c50_calibrated
specimen:
  shape: box
  size: [0.45, 0.20, 0.20]
  tets_per_width: 4
  mesh_jitter: 0.15
  skin: linked
material:
  young_modulus: 29800340307.326065
  poisson_ratio: 0.20370944913835048
  density: 2400
  micro_macro:
    alpha: 3.8161665457275742
    beta: 3.0519088134204253
    gamma: 4.9161694140130425
  tension_cutoff: 3417444.8190037669
  cohesion: 19287929.02683546
  softening: 4.8956306064017721
  friction_angle_cohesive: 30
  friction_angle_contact: 30
  mtl:
    enabled: true
    beta_r: 5
    eta: 9.7981061807794863
    frame: carried
  model: cohesive_mtl
test:
  strain_rate: 0.5
  strain_rate_tension: 0.05
  platen_lateral: frictionless
  stop: {post_peak_stress_ratio: 0.3, post_peak_stress_ratio_tension: 0.1, max_strain: 0.01}
  type: [elastic, compression, tension]
targets:
  young_modulus: 30e9
  poisson_ratio: 0.20
  compressive_strength: 67e6
  tensile_strength: 4.7e6
  ductility_D05: 1.45e-3
calibration:
  stages: [elastic, strength, ductility]
  tolerance: {young_modulus: 0.01, poisson_ratio: 0.01, compressive_strength: 0.01, tensile_strength: 0.01, fracture_energy: 0.10, ductility_D05: 0.10}
  max_runs: 60
solver:
  local_damping: 0.2
