# Dining table set for two, 1.4 m x 0.9 m, the diners facing each other across
# the table (one at the near edge, one at the far edge).
# Habits: each plate centred at its diner's edge; each fork on the diner's left
# and knife on the diner's right -- so the far diner's fork is on the viewer's
# right (the far setting is the near one turned by 180 degrees); each wine
# glass above its knife; the candle in the centre; shared things (the salad
# bowl, the wine bottle) on the free sides, between the two diners.
support: { size: [1.4, 0.9], colour: [120, 80, 50] }
camera: { eye: [0.0, -1.00, 0.90], target: [0.0, 0.05, 0.0] }
objects:
  - { id: 2,  class: plate,      position: [0.00, -0.28],  yaw: 0.0,    size: [0.26, 0.26, 0.025], colour: white }
  - { id: 3,  class: fork,       position: [-0.165, -0.28], yaw: 0.0,   size: [0.025, 0.19, 0.015], colour: grey }
  - { id: 4,  class: knife,      position: [0.16, -0.28],  yaw: 0.0,    size: [0.02, 0.22, 0.012], colour: grey }
  - { id: 5,  class: wine glass, position: [0.19, -0.10],  yaw: 0.0,    size: [0.085, 0.085, 0.21] }
  - { id: 6,  class: plate,      position: [0.00, 0.28],   yaw: 3.1416, size: [0.26, 0.26, 0.025], colour: white }
  - { id: 7,  class: fork,       position: [0.165, 0.28],  yaw: 3.1416, size: [0.025, 0.19, 0.015], colour: grey }
  - { id: 8,  class: knife,      position: [-0.16, 0.28],  yaw: 3.1416, size: [0.02, 0.22, 0.012], colour: grey }
  - { id: 9,  class: wine glass, position: [-0.19, 0.10],  yaw: 3.1416, size: [0.085, 0.085, 0.21] }
  - { id: 10, class: candle,     position: [0.00, 0.00],   yaw: 0.0,    size: [0.07, 0.07, 0.18], colour: white }
  - { id: 11, class: bottle,     position: [0.45, 0.00],   yaw: 0.0,    size: [0.08, 0.08, 0.30], colour: [90, 20, 40] }
  - { id: 12, class: bowl,       position: [-0.45, 0.00],  yaw: 0.0,    size: [0.22, 0.22, 0.09], colour: green }
