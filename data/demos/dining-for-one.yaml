# Dining table set for one, 1.2 m x 0.8 m; the diner sits at the near edge.
# Habits: the plate centred in front of the diner, 5 cm from the edge, the
# soup bowl on it; the fork left of the plate, the knife right with the spoon
# right of the knife; the water glass above the knife tip; salt and pepper,
# the vase and the water bottle in the middle of the table, out of reach of the
# elbows.
support: { size: [1.2, 0.8], colour: white }
objects:
  - { id: 2,  class: plate,    position: [0.00, -0.20],  yaw: 0.0, size: [0.27, 0.27, 0.025], colour: white }
  - { id: 3,  class: bowl,     position: [0.00, -0.20],  yaw: 0.0, size: [0.16, 0.16, 0.06], colour: blue, on: 2 }
  - { id: 4,  class: fork,     position: [-0.17, -0.20], yaw: 0.0, size: [0.025, 0.19, 0.015], colour: grey }
  - { id: 5,  class: knife,    position: [0.165, -0.20], yaw: 0.0, size: [0.02, 0.22, 0.012], colour: grey }
  - { id: 6,  class: spoon,    position: [0.21, -0.20],  yaw: 0.0, size: [0.04, 0.17, 0.02], colour: grey }
  - { id: 7,  class: glass,    position: [0.17, 0.00],   yaw: 0.0, size: [0.075, 0.075, 0.13] }
  - { id: 8,  class: vase,     position: [0.00, 0.22],   yaw: 0.0, size: [0.12, 0.12, 0.28], colour: purple }
  - { id: 9,  class: canister, position: [-0.12, 0.18],  yaw: 0.0, size: [0.06, 0.06, 0.10], colour: white }
  - { id: 10, class: canister, position: [-0.20, 0.18],  yaw: 0.0, size: [0.06, 0.06, 0.10], colour: black }
  - { id: 11, class: bottle,   position: [0.22, 0.22],   yaw: 0.0, size: [0.08, 0.08, 0.30], colour: green }
