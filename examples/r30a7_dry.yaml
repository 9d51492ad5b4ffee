# R30A7_dry (Omar & Daudeville 2026): uniaxial elastic, compression and tension tests of the paper's reference specimen,
# a 0.45 x 0.20 x 0.20 m prism packed from 4 tetrahedra across its width (radius ratio 3, Z = 12),
# with the local parameters of the paper's Table 5 (MTL on, beta_r = eta = 5) and its Table 3 targets.
#   build/cdem run examples/r30a7_dry.yaml -o out/r30a7_dry
#   build/cdem run examples/r30a7_dry.yaml -o out/r30a7_dry_no_mtl --set material.mtl.enabled=false
specimen:
  shape: box
  size: [0.45, 0.20, 0.20]
  tets_per_width: 4
  box_mesh: structured         # a grid of cells of six tets, "4 tetrahedra per side" (paper, Fig. 2),
                               # its nodes jittered by the seed (mesh_jitter 0.15, the default)
  target_compactness: 0.615    # 9 384 DEs (paper: 8 630); at 7 tets per width 45 534 (paper: 48 243)
  skin: bare                   # the paper's linking (the default, linked, is beyond the paper)
  radius_ratio: 3
  platen_thickness: 0.025
  coordination: 12
  seed: 1
material:
  young_modulus: 26e9
  poisson_ratio: 0.16
  density: 2400
  tension_cutoff: 2.3e6  # T, Pa
  cohesion: 4.5e6  # C0, Pa
  softening: 6  # zeta
  friction_angle_cohesive: 30  # docs/model.md 2: not given by the paper
  friction_angle_contact: 30
  mtl: {enabled: true, beta_r: 5, eta: 5}
test:
  type: [elastic, compression, tension]  # elastic: E and nu below any rolling plasticity
  strain_rate: 0.3             # compression, 1/s: quasi-static for this weaker concrete (Ek/Ee 2.4e-3 at 0.5/s)
  strain_rate_tension: 0.04
  platen_lateral: free         # a linked layer of DEs, as in the paper (the default, frictionless, is beyond it)
  stop: {post_peak_stress_ratio: 0.3, max_strain: 0.01}
targets:                       # measured (Table 3; D0.5 from Table 6)
  young_modulus: 26e9
  poisson_ratio: 0.16
  compressive_strength: 42e6
  tensile_strength: 3.8e6
  ductility_D05: 1.56e-3
solver:
  local_damping: 0.2
