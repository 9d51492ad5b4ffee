# Cohesive link under pure normal motion (docs/model.md 1.4): open to the tensile peak, into softening,
# unload on the secant to zero force, close into compression (Kn restored), reopen to rupture.
#   build/cdem law examples/law_tension_softening.yaml -o out/law/law_tension_softening
# Ra = 6 mm, Rb = 4 mm, D_init = 10.2 mm, so Sint = pi (4 mm)^2 = 5.0265e-5 m^2,
# Kn = 1.7521e8 N/m, T Sint = 183.47 N, delta_e = T Sint / Kn = 1.047128 um,
# delta_max = (1 + zeta) delta_e = 14.66 um. The first segment ends exactly at delta_e, so the
# largest tension in law.csv is T Sint.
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
  - {translate_b: [1.04712822222e-6, 0, 0], steps: 200}    # to the peak: Fn = -T Sint (intact)
  - {translate_b: [4.0e-6, 0, 0], steps: 400}              # softening to delta = 5.05 um (damaged)
  - {translate_b: [-5.04712822222e-6, 0, 0], steps: 400}   # unload on the secant to delta = 0, Fn = 0
  - {translate_b: [-2.0e-6, 0, 0], steps: 200}             # close: compression with Kn, Fn = +350 N
  - {translate_b: [2.0e-5, 0, 0], steps: 2000}             # reopen past delta_max: broken, Fn = 0
