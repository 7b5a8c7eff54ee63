# Living-room coffee table, 1.1 m x 0.6 m, in front of the sofa (the sofa is
# on the viewer's side).
# Habits: the snack bowl in the middle, reachable from every seat; the plant
# and a candle at the back-left corner; a magazine back-right with the TV
# remote lying on it; a second remote across the front edge by the sofa; two
# mugs at the front, one per seat, handles turned to each drinker; the tissue
# box at the back, centred.
support: { size: [1.1, 0.6], colour: [100, 70, 45] }
camera: { eye: [0.0, -0.85, 0.70], target: [0.0, 0.03, 0.0] }
objects:
  - { id: 2,  class: bowl,       position: [0.00, 0.05],   yaw: 0.0,   size: [0.20, 0.20, 0.08], colour: orange }
  - { id: 3,  class: plant pot,  position: [-0.38, 0.12],  yaw: 0.0,   size: [0.16, 0.16, 0.18], colour: green }
  - { id: 4,  class: candle,     position: [-0.20, 0.17],  yaw: 0.0,   size: [0.08, 0.08, 0.10], colour: white }
  - { id: 5,  class: book,       position: [0.34, 0.08],   yaw: -0.25, size: [0.21, 0.28, 0.01], colour: red }
  - { id: 6,  class: remote,     position: [0.32, 0.06],   yaw: -0.4,  size: [0.05, 0.19, 0.022], colour: black, on: 5 }
  - { id: 7,  class: remote,     position: [-0.05, -0.19], yaw: 1.45,  size: [0.045, 0.17, 0.02], colour: grey }
  - { id: 8,  class: mug,        position: [0.16, -0.16],  yaw: -0.6,  size: [0.12, 0.09, 0.10], colour: blue }
  - { id: 9,  class: mug,        position: [-0.30, -0.12], yaw: 2.4,   size: [0.11, 0.085, 0.095], colour: yellow }
  - { id: 10, class: tissue box, position: [0.00, 0.23],   yaw: 0.0,   size: [0.24, 0.12, 0.09], colour: white }
