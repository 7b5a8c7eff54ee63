# Electronics hobby workbench, 1.5 m x 0.7 m, right-handed maker.
# Habits: the parts organiser and the screw jars in a row along the back
# wall, the soldering tin and the spray can at the back-right, all within an
# arm's reach; the clamp lamp at the back-left shining on the work area; the
# project box in the centre front, where the work is done; the notebook and
# pencil front-right for notes (pencil on the right of the notebook); the
# safety-glasses case at the front; the coffee mug at the far left, away from
# the electronics.
support: { size: [1.5, 0.7], colour: [170, 140, 100] }
camera: { eye: [0.0, -1.00, 0.90], target: [0.0, 0.05, 0.0] }
objects:
  - { id: 2,  class: box,          position: [-0.25, 0.22],  yaw: 0.0,  size: [0.38, 0.22, 0.12], colour: blue }
  - { id: 3,  class: lamp,         position: [-0.60, 0.20],  yaw: 0.0,  size: [0.22, 0.22, 0.48], colour: black }
  - { id: 4,  class: jar,          position: [0.02, 0.25],   yaw: 0.0,  size: [0.08, 0.08, 0.10] }
  - { id: 5,  class: jar,          position: [0.12, 0.25],   yaw: 0.0,  size: [0.08, 0.08, 0.10] }
  - { id: 6,  class: jar,          position: [0.22, 0.25],   yaw: 0.0,  size: [0.08, 0.08, 0.10] }
  - { id: 7,  class: tin,          position: [0.45, 0.22],   yaw: 0.0,  size: [0.15, 0.15, 0.05], colour: grey }
  - { id: 8,  class: can,          position: [0.65, 0.25],   yaw: 0.0,  size: [0.065, 0.065, 0.20], colour: red }
  - { id: 9,  class: box,          position: [-0.05, -0.12], yaw: 0.0,  size: [0.20, 0.15, 0.06], colour: black }
  - { id: 10, class: notebook,     position: [0.50, -0.15],  yaw: -0.1, size: [0.15, 0.21, 0.01], colour: white }
  - { id: 11, class: pencil,       position: [0.62, -0.15],  yaw: -0.1, size: [0.008, 0.175, 0.008], colour: yellow }
  - { id: 12, class: glasses case, position: [0.22, -0.25],  yaw: 0.0,  size: [0.16, 0.065, 0.04], colour: orange }
  - { id: 13, class: mug,          position: [-0.55, -0.15], yaw: 0.3,  size: [0.12, 0.09, 0.10], colour: white }
