# Right-handed office desk, 1.4 m x 0.7 m, seen from the chair.
# Habits: the monitor centred at the back, an arm's length away; the keyboard
# centred in front of it; the mouse right of the keyboard (right hand), about
# 5 cm from it; the coffee mug right of the monitor within reach of the right
# hand; notes on the left with the pen on the notebook's right side (written
# on with the right hand); the desk lamp back-left so the writing hand casts no
# shadow; the phone on the left, away from the mouse; a plant in the far
# right corner.
support: { size: [1.4, 0.7], colour: [190, 160, 120] }
camera: { eye: [0.0, -0.90, 0.80], target: [0.0, 0.05, 0.0] }
objects:
  - { id: 2,  class: monitor,   position: [0.00, 0.22],   yaw: 0.0,  size: [0.55, 0.18, 0.42], colour: black }
  - { id: 3,  class: keyboard,  position: [0.00, -0.12],  yaw: 0.0,  size: [0.44, 0.14, 0.03], colour: grey }
  - { id: 4,  class: mouse,     position: [0.31, -0.12],  yaw: -0.1, size: [0.065, 0.11, 0.04], colour: black }
  - { id: 5,  class: mug,       position: [0.45, 0.06],   yaw: 0.3,  size: [0.12, 0.09, 0.10], colour: white }
  - { id: 6,  class: notebook,  position: [-0.42, -0.10], yaw: 0.15, size: [0.15, 0.21, 0.01], colour: blue }
  - { id: 7,  class: pen,       position: [-0.30, -0.10], yaw: 0.15, size: [0.012, 0.14, 0.012], colour: black }
  - { id: 8,  class: phone,     position: [-0.60, 0.02],  yaw: 0.0,  size: [0.075, 0.15, 0.008] }
  - { id: 9,  class: lamp,      position: [-0.55, 0.22],  yaw: 0.0,  size: [0.18, 0.18, 0.45], colour: grey }
  - { id: 10, class: plant pot, position: [0.58, 0.24],   yaw: 0.0,  size: [0.12, 0.12, 0.14], colour: green }
