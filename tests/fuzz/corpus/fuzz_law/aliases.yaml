pair: {radius_a: 0.006, radius_b: 0.006, gap: 0}
path:
  - repeat: 2
    path: &cycle
      - {translate_b: &out [1.0e-6, 0, 0], steps: 4}
      - {translate_b: [-1.0e-6, 0, 0], steps: 4}
  - {repeat: 3, path: *cycle}
  - {translate_b: *out, rotate_a: [0, 0, 1e-4], rotate_b: [0, 0, -1e-4], steps: 2}
