#set pair.gap=1e-5
#set path[0].steps=3
pair: {radius_a: 0.005, radius_b: 0.004, link: contact}
material: {friction_angle_contact: 25}
path:
  - {translate_b: [-1e-5, 0, 0], steps: 10}
  - repeat: 2
    path:
      - {rotate_b: [0, 1e-3, 0], steps: 5}
      - repeat: 2
        path: [{translate_b: [0, 1e-6, 0], steps: 1}]
