# A small C50 specimen for quick trials and the CI physics tests: a 0.20 x 0.10 x 0.10 m prism meshed
# at the reference specimen's element size (5 cm, so the spheres have about the reference radius),
# about 2 100 DEs. Paper parameters (Table 5, MTL on). Each test takes seconds, not minutes.
#   build/cdem run examples/c50_small.yaml -o out/c50_small
specimen:
  shape: box
  size: [0.20, 0.10, 0.10]
  element_size: 0.05
  box_mesh: unstructured       # 2 cells across the width would leave only 1 150 DEs; this mesh gives 2 080
  radius_ratio: 3
  platen_thickness: 0.0125
  coordination: 12
  seed: 1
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
  type: [compression, tension]
  strain_rate: 0.5                 # Ek/Ee 0.9e-3 to 1.35e-3 at the burst before the peak: may warn (0.25/s: < 0.8e-3)
  strain_rate_tension: 0.15        # Ek/Ee 0.67e-3 before the peak (1.2e-3 at 0.2/s)
  stop: {post_peak_stress_ratio: 0.3, max_strain: 0.01}
targets:
  young_modulus: 30e9
  poisson_ratio: 0.20
  compressive_strength: 67e6
  tensile_strength: 4.7e6
  ductility_D05: 1.45e-3
solver:
  local_damping: 0.2
