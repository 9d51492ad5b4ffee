# C50 calibrated on this packing: the reference prism (0.45 x 0.20 x 0.20 m, 4 tets per width), with the
# local parameters identified by cdem calibrate for the Table 3 targets (fc 67, ft 4.7 MPa, E 30 GPa, nu 0.2),
# the fib Model Code 2010 fracture energy and the Table 6 D0.5 (1.45e-3). The main job runs it. Regenerate it:
#   build/cdem calibrate examples/calibrate_c50.yaml -o out/calibrate_c50 --threads 2
#   cp out/calibrate_c50/calibrated.yaml examples/c50_calibrated.yaml   (then put this header back)
# (26 tests, 9 min 13 s on 2 cores, 2026-12-15). Run: build/cdem run examples/c50_calibrated.yaml -o out/c50_calibrated
specimen:
  shape: box
  size: [0.45, 0.20, 0.20]
  tets_per_width: 4
material:
  young_modulus: 29650701080.196301
  poisson_ratio: 0.20243829183382719
  density: 2400
  micro_macro:
    alpha: 4.0040848056313187
    beta: 3.0014534646094639
    gamma: 4.8886807669860088
  tension_cutoff: 3738660.9279477708
  cohesion: 26093055.185968753
  softening: 5.6827696965995234
  friction_angle_cohesive: 30
  friction_angle_contact: 30
  mtl:
    enabled: true
    beta_r: 5
    eta: 5
    frame: carried
test:
  strain_rate: 0.5
  strain_rate_tension: 0.05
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
