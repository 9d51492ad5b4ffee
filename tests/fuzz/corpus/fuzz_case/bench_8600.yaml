# The peer workload of ../shared/peers/README.md: 8 600 spheres in a 0.40 x 0.20 x 0.20 m box,
# links at Z = 12, end layers moving along x at 0.1/s, lateral motion free, damping 0.2, MTL on.
#   build/cdem bench examples/bench_8600.yaml --steps 2000 --threads 1
specimen:
  shape: packing
  file: ../../shared/peers/packing_8600.csv
  platen_thickness: 0.025
  coordination: 12
material:
  young_modulus: 30e9
  poisson_ratio: 0.2
  density: 2400
  tension_cutoff: 3.65e6
  cohesion: 14e6
  softening: 13
  mtl: {enabled: true, beta_r: 5, eta: 5}
test:
  type: compression
  strain_rate: 0.1
solver:
  local_damping: 0.2
