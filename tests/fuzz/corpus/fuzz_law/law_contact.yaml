# A frictional contact between two never-linked spheres (docs/model.md 1.6, with the MTL): start
# 1 um apart (state none), approach into a 2 um overlap (contact), slide until Coulomb friction
# caps the shear force, roll a past the plastic moment, then separate (none, all actions zero).
#   build/cdem law examples/law_contact.yaml -o out/law/law_contact
# Contact stiffness with D_init := Ra + Rb = 10 mm: Kn = 1.787e8 N/m, Ks = 0.1 Kn; overlap 2 um
# gives Fn = 357 N, friction cap Fn tan(30 deg) = 206 N (slip after ~11.5 um);
# Kr = 3016 N.m/rad, Mplas = 0.917 N.m.
pair: {radius_a: 0.006, radius_b: 0.004, gap: 1.0e-6, link: contact}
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
  - {translate_b: [-3.0e-6, 0, 0], steps: 300}    # approach: contact at step 100, overlap 2 um
  - {translate_b: [0, 3.0e-5, 0], steps: 1500}    # slide along y: stick, then slip at |Fs| = 206 N
  - {rotate_a: [0, 0, 1.5e-3], steps: 300}        # roll a about z past Mplas
  - {translate_b: [2.0e-5, 0, 0], steps: 200}     # separate: none, Fn = 0
