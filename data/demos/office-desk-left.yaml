# Left-handed office desk, 1.2 m x 0.7 m, seen from the chair.
# Habits, mirrored for the left hand: the mouse LEFT of a compact keyboard;
# the mug on the left, within reach of the left hand; the notebook on the
# right, turned clockwise as left-handers turn the page, with the pencil on
# its left side; the lamp back-right so the left hand casts no shadow on the
# page; headphones and phone on the left, off the writing area; the monitor
# centred at the back.
support: { size: [1.2, 0.7], colour: [150, 110, 80] }
objects:
  - { id: 2,  class: monitor,    position: [0.03, 0.22],   yaw: 0.0,   size: [0.60, 0.20, 0.45], colour: black }
  - { id: 3,  class: keyboard,   position: [0.05, -0.12],  yaw: 0.0,   size: [0.36, 0.12, 0.025], colour: white }
  - { id: 4,  class: mouse,      position: [-0.20, -0.12], yaw: 0.1,   size: [0.06, 0.10, 0.035], colour: white }
  - { id: 5,  class: mug,        position: [-0.40, 0.02],  yaw: 2.8,   size: [0.11, 0.085, 0.095], colour: red }
  - { id: 6,  class: notebook,   position: [0.43, -0.12],  yaw: -0.15, size: [0.18, 0.25, 0.012], colour: yellow }
  - { id: 7,  class: pencil,     position: [0.28, -0.12],  yaw: -0.15, size: [0.008, 0.17, 0.008], colour: yellow }
  - { id: 8,  class: lamp,       position: [0.47, 0.22],   yaw: 0.0,   size: [0.16, 0.16, 0.42], colour: white }
  - { id: 9,  class: headphones, position: [-0.45, 0.22],  yaw: 0.0,   size: [0.18, 0.09, 0.20], colour: black }
  - { id: 10, class: phone,      position: [-0.47, -0.19], yaw: 0.0,   size: [0.07, 0.145, 0.008] }
