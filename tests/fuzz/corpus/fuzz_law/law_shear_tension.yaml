# Cohesive link opened a little (half the peak elongation, below the tensile strength), then slid
# to shear failure: tension lowers the Mohr-Coulomb strength (docs/model.md 1.5). Once broken the
# crack is open, so the pair carries nothing.
#   build/cdem law examples/law_shear_tension.yaml -o out/law/law_shear_tension
# opening 0.5 um gives Fn = -87.6 N, strength Sint C0 + Fn tan(Phi_i) = 703.7 - 50.6 = 653 N,
# reached after ~37 um of sliding (Ks = 1.752e7 N/m).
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
  - {translate_b: [5.0e-7, 0, 0], steps: 100}     # open: Fn = -87.6 N (intact, below the peak)
  - {translate_b: [0, 6.0e-5, 0], steps: 1500}    # slide along y: shear failure at ~37 um
