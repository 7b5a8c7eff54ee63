# A crowded desk, 1.2 m x 0.8 m, twelve objects: the scene of `gopla-bench-place`
# and of the crowded-scene tests. Table frame: x right, y away from the viewer, z up.
support: { size: [1.2, 0.8] }
objects:
  - { id: 2,  class: monitor,  position: [0.00, 0.28],   yaw: 0.0 }
  - { id: 3,  class: keyboard, position: [0.00, -0.02],  yaw: 0.0 }
  - { id: 4,  class: mouse,    position: [0.28, -0.03],  yaw: 0.1 }
  - { id: 5,  class: mug,      position: [0.40, 0.12],   yaw: 0.5, colour: red }
  - { id: 6,  class: book,     position: [-0.42, 0.20],  yaw: 0.3, colour: blue }
  - { id: 7,  class: book,     position: [-0.44, -0.12], yaw: -0.2, colour: green }
  - { id: 8,  class: phone,    position: [-0.22, -0.22], yaw: 0.0 }
  - { id: 9,  class: bottle,   position: [0.48, -0.20],  yaw: 0.0, colour: green }
  - { id: 10, class: bowl,     position: [0.25, 0.28],   yaw: 0.0, colour: white }
  - { id: 11, class: pen,      position: [0.16, -0.25],  yaw: 0.4 }
  - { id: 12, class: lamp,     position: [-0.30, 0.30],  yaw: 0.0 }
  - { id: 13, class: can,      position: [-0.15, 0.12],  yaw: 0.0, colour: red }
