# The benchmark on the peer codes' packing, for a side-by-side comparison with YADE and ESyS-Particle
# run on the same spheres: 8 600 spheres (x,y,z,r in m) in a 0.40 x 0.20 x 0.20 m box, radii in
# [2.99, 8.96] mm, compactness 0.600, 51 601 links at Z = 12 over all DEs. The packing file and the
# peers' figures were produced outside this repository and are not shipped with it: put the file
# beside this one as packing_8600.csv, or name it with --set (a relative path is taken from this
# file's folder, examples/):
#   build/cdem bench examples/bench_peer_packing.yaml --steps 2000 --threads 1 --set specimen.file=/path/to/packing_8600.csv
# Same load as examples/bench_8600.yaml: end layers moving along x at 0.1/s, lateral motion free,
# damping 0.2, MTL on.
specimen:
  shape: packing
  file: packing_8600.csv
  platen_thickness: 0.025
  coordination: 12
  coordination_over: all        # the peers' links: every pair within 1.4431 (ri + rj), Z = 12 over all DEs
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
