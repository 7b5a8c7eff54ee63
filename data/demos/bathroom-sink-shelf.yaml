# Bathroom shelf above the sink, 0.7 m x 0.22 m (a narrow glass shelf).
# Habits: the tooth glass at the left end; the toothbrushes lying across the
# front next to it, parallel to the edge; the soap on its dish in the middle,
# within reach over the tap; the hand-wash bottle and the cream jar at the
# right end; everything in one row because the shelf is shallow.
support: { size: [0.70, 0.22], colour: [200, 220, 225] }
camera: { eye: [0.0, -0.45, 0.42], target: [0.0, 0.0, 0.03] }
objects:
  - { id: 2, class: glass,      position: [-0.27, 0.02],   yaw: 0.0,    size: [0.075, 0.075, 0.11] }
  - { id: 3, class: toothbrush, position: [-0.12, -0.045], yaw: 1.5708, size: [0.015, 0.185, 0.02], colour: blue }
  - { id: 4, class: toothbrush, position: [-0.12, -0.085], yaw: 1.5708, size: [0.015, 0.185, 0.02], colour: pink }
  - { id: 5, class: soap dish,  position: [0.05, 0.00],    yaw: 1.5708, size: [0.10, 0.13, 0.03], colour: white }
  - { id: 6, class: soap,       position: [0.05, 0.00],    yaw: 1.5708, size: [0.06, 0.09, 0.03], colour: yellow, on: 5 }
  - { id: 7, class: bottle,     position: [0.18, 0.02],    yaw: 0.0,    size: [0.07, 0.07, 0.20], colour: green }
  - { id: 8, class: jar,        position: [0.28, 0.02],    yaw: 0.0,    size: [0.07, 0.07, 0.08], colour: white }
