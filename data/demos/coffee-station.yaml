# Coffee station on a kitchen counter, 1.0 m x 0.6 m (the counter section by
# the wall; the wall is at the back).
# Habits: the storage canisters (coffee, sugar, tea) lined up against the wall,
# tallest first; the biscuit jar and cookie tin at the back too; mugs ready at
# the front, handles turned to the right hand; the spoon between mugs and milk;
# the milk carton front-right; a cup on its saucer at the right end.
support: { size: [1.0, 0.6], colour: [230, 230, 225] }
objects:
  - { id: 2,  class: canister,    position: [-0.35, 0.20],  yaw: 0.0, size: [0.11, 0.11, 0.20], colour: black }
  - { id: 3,  class: canister,    position: [-0.22, 0.20],  yaw: 0.0, size: [0.10, 0.10, 0.17], colour: white }
  - { id: 4,  class: canister,    position: [-0.10, 0.20],  yaw: 0.0, size: [0.09, 0.09, 0.15], colour: green }
  - { id: 5,  class: jar,         position: [0.03, 0.20],   yaw: 0.0, size: [0.11, 0.11, 0.16] }
  - { id: 6,  class: tin,         position: [0.30, 0.17],   yaw: 0.0, size: [0.20, 0.20, 0.08], colour: blue }
  - { id: 7,  class: mug,         position: [-0.30, -0.12], yaw: 0.3, size: [0.12, 0.09, 0.10], colour: white }
  - { id: 8,  class: mug,         position: [-0.14, -0.12], yaw: 0.3, size: [0.12, 0.09, 0.10], colour: yellow }
  - { id: 9,  class: spoon,       position: [0.00, -0.13],  yaw: 0.0, size: [0.035, 0.15, 0.012], colour: grey }
  - { id: 10, class: milk carton, position: [0.20, -0.10],  yaw: 0.0, size: [0.07, 0.07, 0.20], colour: white }
  - { id: 11, class: saucer,      position: [0.38, -0.14],  yaw: 0.0, size: [0.14, 0.14, 0.015], colour: white }
  - { id: 12, class: cup,         position: [0.38, -0.14],  yaw: 0.0, size: [0.08, 0.08, 0.09], colour: white, on: 11 }
