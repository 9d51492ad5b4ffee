specimen: {shape: box, size: &s [0.1, 0.05, 0.05], radius_ratio: 2.5, mesh_jitter: 0.1}
material: &m {young_modulus: 30e9, poisson_ratio: 0.2, mtl: {enabled: true}}
test:
  type: [compression, tension]
  elastic_window: &w [0.1, 0.4]
  elastic_test_window: *w
  stop: {max_strain: 0.004, post_peak_stress_ratio_tension: 0.5}
targets: {young_modulus: 30e9, tensile_strength: 3e6, fracture_energy: 100, peak_strain: 2e-3}
