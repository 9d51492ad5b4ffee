# C50 calibrated on the reference prism (0.45 x 0.20 x 0.20 m, 4 tets per width, the default jittered grid and
# linked skin), over the packings of the seeds 1, 2, 3 (calibration.seeds: their mean fitted), with the local
# parameters identified by cdem calibrate for the Table 3 targets (fc 67, ft 4.7 MPa, E 30 GPa, nu 0.2), the
# fib Model Code 2010 fracture energy and the Table 6 D0.5 (1.45e-3). The main job runs it. Regenerate it:
#   build/cdem calibrate examples/calibrate_c50.yaml -o out/calibrate_c50 --threads 2
#   cp out/calibrate_c50/calibrated.yaml examples/c50_calibrated.yaml   (then put this header back)
# (33 parameter sets, 25 on seed 1 then 8 on the three seeds, 2026-12-22). Means over seeds 1-3 and their sd:
# E 30.00 GPa (sd 0.4 %), nu 0.2005 (0.5 %), fc 67.52 MPa (2.2 %), ft 4.701 MPa (2.1 %), G_F 153 J/m2 (20 %),
# D0.5 1.58e-3 (9.8 %). This run is seed 1 (--set specimen.seed=N for another packing).
# Run: build/cdem run examples/c50_calibrated.yaml -o out/c50_calibrated
specimen:
  shape: box
  size: [0.45, 0.20, 0.20]
  tets_per_width: 4
material:
  young_modulus: 29863469453.903233
  poisson_ratio: 0.20217830508828702
  density: 2400
  micro_macro:
    alpha: 4.0356429238794753
    beta: 3.2288253543904357
    gamma: 5.1039777961471335
  tension_cutoff: 3603025.6835370804
  cohesion: 65533217.429977939
  softening: 5.0260865349625137
  friction_angle_cohesive: 30
  friction_angle_contact: 30
  mtl:
    enabled: true
    beta_r: 5
    eta: 5.113138771428571
    frame: carried
  model: cohesive_mtl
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
