#set specimen.size=[0.1, 0.05, 0.05]
#set material.mtl={enabled: true, eta: 4}
#set test.stop.max_strain=2e-3
specimen: {shape: cylinder, diameter: 0.05, height: 0.1, skin: linked, coordination_over: all}
material: {young_modulus: 30e9, poisson_ratio: 0.2, micro_macro: {alpha: 3.3, beta: 0.4, gamma: 0.1}}
test: {type: elastic, elastic_test_window: [0.2, 0.8], platen_lateral: fixed}
calibration:
  stages: [elastic, strength]
  tolerance: {young_modulus: 0.02}
  stiffness_ratios: [0, 0.5, 1]
  bounds: {eta: [1, 10]}
solver: {local_damping: 0.1, rotational_inertia_scale: 10}
output: {vtk_every_strain: 1e-3, checkpoint_every_seconds: 0}
