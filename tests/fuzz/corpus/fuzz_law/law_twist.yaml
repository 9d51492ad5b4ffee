# Twist of a cohesive link: rotations about the normal (x) only. The MTL has no torsion
# (theta_r is projected on the contact plane, Eq. 7) and the contact point does not move, so
# every force and moment stays zero and the link stays intact.
#   build/cdem law examples/law_twist.yaml -o out/law/law_twist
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
  - {rotate_a: [5.0e-3, 0, 0], steps: 500}                            # twist a
  - {rotate_b: [-5.0e-3, 0, 0], steps: 500}                           # twist b the other way
  - {rotate_a: [-5.0e-3, 0, 0], rotate_b: [5.0e-3, 0, 0], steps: 500}  # both back together
