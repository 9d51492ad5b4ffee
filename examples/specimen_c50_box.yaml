# The paper's reference specimen (Omar & Daudeville 2026, section 3.1): a 0.45 x 0.20 x 0.20 m
# prism, 4 tetrahedra across the 0.20 m width, radius ratio 3, Z = 12, 2.5 cm platens at each end.
#   build/cdem pack examples/specimen_c50_box.yaml -o out/pack
specimen:
  shape: box
  size: [0.45, 0.20, 0.20]
  tets_per_width: 4
  box_mesh: structured         # a grid of cells of six tets, "4 tetrahedra per side" (paper, Fig. 2),
                               # its nodes jittered by the seed (mesh_jitter 0.15, the default)
  target_compactness: 0.615    # 9 384 DEs (paper: 8 630); at 7 tets per width 45 534 (paper: 48 243)
  radius_ratio: 3
  platen_thickness: 0.025
  coordination: 12
  seed: 1
