# A 2.0 x 1.0 x 1.0 m block at the reference DE size (structured mesh of 5 cm cells): 821 781 DEs,
# 4.79 M links, the structural-scale workload of docs/performance.md "A million DEs on one machine".
#   build/cdem bench examples/block_1m.yaml --steps 1000 --threads 2     (about 2.5 minutes, 0.64-0.70 GB)
specimen:
  shape: box
  size: [2.0, 1.0, 1.0]
  element_size: 0.05
  box_mesh: structured
  mesh_jitter: 0               # the exact grid and the bare skin: the packing of the recorded speed figures
  skin: bare
  target_compactness: 0.615
  radius_ratio: 3
  platen_thickness: 0.025
  coordination: 12
  seed: 1
material:
  young_modulus: 30e9
  poisson_ratio: 0.2
  density: 2400
test:
  type: compression
  strain_rate: 0.1
  platen_lateral: free         # linked end layers: the load of the recorded speed figures
