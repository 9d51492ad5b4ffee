# Cyclic rolling of a cohesive link (MTL, docs/model.md 1.7): sphere a turns about z (perpendicular to
# the normal x) past the plastic moment, back through zero to the opposite side, and back, 3 cycles.
#   build/cdem law examples/law_rolling_cyclic.yaml -o out/law/law_rolling_cyclic
# r = 4 mm, Kr = beta_r E pi r^4 / (4 D_init) = 2957 N.m/rad, Mplas = eta T pi r^3 / 4 = 0.917 N.m,
# rolling yield angle 3.1e-4 rad. Turning a alone rolls the contact by ra/D = 0.598 of a's angle,
# so a yields after ~5.2e-4 rad; the amplitude 1.5e-3 rad is ~2.9 times that. The contact point
# of a also slides by ra*angle (9 um, |Fs| = 160 N, far below the shear strength 704 N).
pair: {radius_a: 0.006, radius_b: 0.004, gap: 2.0e-4, link: cohesive}
material:                      # C50 with the MTL (docs/model.md 4, Table 5); micro_macro: the MTL defaults
  young_modulus: 30e9
  poisson_ratio: 0.2
  tension_cutoff: 3.65e6          # T
  cohesion: 14e6                  # C0
  softening: 13                   # zeta
  friction_angle_cohesive: 30     # Phi_i
  friction_angle_contact: 30      # Phi_c
  mtl: {enabled: true, beta_r: 5, eta: 5}
path:
  - repeat: 3
    path:
      - {rotate_a: [0, 0, 1.5e-3], steps: 300}    # roll past Mplas: plateau |M| = Mplas
      - {rotate_a: [0, 0, -3.0e-3], steps: 600}   # reverse through zero to the other side
      - {rotate_a: [0, 0, 1.5e-3], steps: 300}    # back to a's initial orientation
