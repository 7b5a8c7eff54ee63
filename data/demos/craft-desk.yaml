# Craft desk for watercolour painting, 1.2 m x 0.6 m, right-handed painter.
# Habits: the sketchbook centred in front of the painter; the pencils on its
# right; the paint palette (a tin) and the brush-water glass on the right,
# where the brush hand reaches them without crossing the paper; the brush jar
# and the lamp at the back-left; the supplies box at the back in the middle; a
# jar of buttons at the left within reach.
support: { size: [1.2, 0.6], colour: [235, 225, 205] }
objects:
  - { id: 2,  class: lamp,     position: [-0.48, 0.18],  yaw: 0.0,  size: [0.18, 0.18, 0.45], colour: white }
  - { id: 3,  class: jar,      position: [-0.30, 0.20],  yaw: 0.0,  size: [0.09, 0.09, 0.14] }
  - { id: 4,  class: glass,    position: [0.30, 0.10],   yaw: 0.0,  size: [0.08, 0.08, 0.10] }
  - { id: 5,  class: tin,      position: [0.30, -0.10],  yaw: 0.0,  size: [0.19, 0.13, 0.04], colour: white }
  - { id: 6,  class: notebook, position: [0.00, -0.12],  yaw: 0.05, size: [0.21, 0.29, 0.015], colour: white }
  - { id: 7,  class: pencil,   position: [0.15, -0.14],  yaw: 0.05, size: [0.008, 0.175, 0.008], colour: green }
  - { id: 8,  class: pencil,   position: [0.18, -0.14],  yaw: 0.05, size: [0.008, 0.175, 0.008], colour: red }
  - { id: 9,  class: box,      position: [0.00, 0.18],   yaw: 0.0,  size: [0.30, 0.20, 0.10], colour: pink }
  - { id: 10, class: jar,      position: [-0.22, -0.02], yaw: 0.0,  size: [0.07, 0.07, 0.08], colour: purple }
