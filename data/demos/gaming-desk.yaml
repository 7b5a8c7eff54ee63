# Gaming desk, 1.4 m x 0.75 m, right-handed player.
# Habits: a wide monitor centred at the back with a speaker either side; the
# keyboard shifted left of centre to leave a large mouse area on the right; the
# mouse well right of the keyboard; headphones parked front-left; drinks (an
# energy-drink can, a water bottle) on the right, away from the keyboard; the
# phone between keyboard and left speaker.
support: { size: [1.4, 0.75], colour: [75, 75, 80] }
camera: { eye: [0.0, -0.95, 0.80], target: [0.0, 0.05, 0.0] }
objects:
  - { id: 2,  class: monitor,    position: [0.00, 0.23],   yaw: 0.0, size: [0.70, 0.22, 0.50], colour: black }
  - { id: 3,  class: keyboard,   position: [-0.08, -0.12], yaw: 0.0, size: [0.44, 0.15, 0.035], colour: black }
  - { id: 4,  class: mouse,      position: [0.28, -0.12],  yaw: 0.0, size: [0.07, 0.125, 0.042], colour: red }
  - { id: 5,  class: speaker,    position: [-0.50, 0.22],  yaw: 0.2, size: [0.10, 0.12, 0.20], colour: grey }
  - { id: 6,  class: speaker,    position: [0.50, 0.22],   yaw: -0.2, size: [0.10, 0.12, 0.20], colour: grey }
  - { id: 7,  class: headphones, position: [-0.57, -0.18], yaw: 0.0, size: [0.19, 0.09, 0.21], colour: red }
  - { id: 8,  class: phone,      position: [-0.40, 0.03],  yaw: 0.3, size: [0.075, 0.16, 0.009] }
  - { id: 9,  class: can,        position: [0.52, -0.05],  yaw: 0.0, size: [0.066, 0.066, 0.115], colour: green }
  - { id: 10, class: bottle,     position: [0.62, 0.20],   yaw: 0.0, size: [0.07, 0.07, 0.24], colour: blue }
