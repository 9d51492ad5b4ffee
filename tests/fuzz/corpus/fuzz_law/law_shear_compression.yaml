# Cohesive link compressed, then slid until the Mohr-Coulomb criterion f1 (docs/model.md 1.5) breaks
# it, then slid on: the broken link is a frictional contact, |Fs| = Fn tan(Phi_c).
#   build/cdem law examples/law_shear_compression.yaml -o out/law/law_shear_compression
# Kn = 1.7521e8 N/m, Ks = 0.1 Kn; compression 2 um gives Fn = 350 N, shear strength
# Sint C0 + Fn tan(Phi_i) = 703.7 + 202.3 = 906 N, reached after ~52 um of sliding;
# afterwards |Fs| = Fn tan(30 deg) ~ 200 N.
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
  - {translate_b: [-2.0e-6, 0, 0], steps: 200}    # compress: Fn = +350 N (intact)
  - {translate_b: [0, 8.0e-5, 0], steps: 2000}    # slide along y: shear failure, then friction
