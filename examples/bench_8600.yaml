# Throughput benchmark (`cdem bench`), self-contained: the paper's reference prism, 0.45 x 0.20 x 0.20 m,
# packed by cdem at its defaults (structured mesh, 4 tets per width, radius ratio 3, compactness
# 0.615: 8 952 DEs), links at Z = 12 over the interior DEs, 2.5 cm platens moving along x at 0.1/s,
# lateral motion free, damping 0.2, MTL on. The timed steps come before the peak (no link breaks).
#   build/cdem bench examples/bench_8600.yaml --steps 2000 --threads 1
# The packing takes about a second and is not in the timed figures. For the peer codes' own
# packing (8 600 spheres, a file from outside this repository) see examples/bench_peer_packing.yaml.
specimen:
  shape: box
  size: [0.45, 0.20, 0.20]
  tets_per_width: 4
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
  tension_cutoff: 3.65e6
  cohesion: 14e6
  softening: 13
  mtl: {enabled: true, beta_r: 5, eta: 5}
test:
  type: compression
  strain_rate: 0.1
  platen_lateral: free         # linked end layers: the load of the recorded speed figures
solver:
  local_damping: 0.2
