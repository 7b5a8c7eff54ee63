# Cafe table, 0.6 m x 0.6 m, one guest at the near edge.
# Habits: the coffee on its saucer front-right with the spoon beside it, on the
# right-hand side; the dessert plate front-left with the fork resting on it;
# the water glass behind the coffee; the sugar dispenser and the small vase in
# the middle at the back where the waiter left them; the phone at the
# left edge.
support: { size: [0.60, 0.60], colour: [60, 60, 60] }
camera: { eye: [0.0, -0.55, 0.55], target: [0.0, 0.0, 0.03] }
objects:
  - { id: 2,  class: saucer,   position: [0.10, -0.13],  yaw: 0.0,  size: [0.14, 0.14, 0.015], colour: white }
  - { id: 3,  class: cup,      position: [0.10, -0.13],  yaw: 0.0,  size: [0.085, 0.085, 0.09], colour: white, on: 2 }
  - { id: 4,  class: spoon,    position: [0.215, -0.13], yaw: 0.0,  size: [0.03, 0.14, 0.012], colour: grey }
  - { id: 5,  class: plate,    position: [-0.12, -0.14], yaw: 0.0,  size: [0.19, 0.19, 0.02], colour: white }
  - { id: 6,  class: fork,     position: [-0.10, -0.14], yaw: 0.5,  size: [0.022, 0.17, 0.012], colour: grey, on: 5 }
  - { id: 7,  class: glass,    position: [0.17, 0.07],   yaw: 0.0,  size: [0.07, 0.07, 0.12] }
  - { id: 8,  class: canister, position: [-0.05, 0.16],  yaw: 0.0,  size: [0.065, 0.065, 0.11], colour: white }
  - { id: 9,  class: vase,     position: [0.05, 0.17],   yaw: 0.0,  size: [0.09, 0.09, 0.18], colour: blue }
  - { id: 10, class: phone,    position: [-0.20, 0.10],  yaw: -0.2, size: [0.072, 0.147, 0.008] }
