# A dining table, 1.2 m x 0.8 m, laid for nobody yet: the centrepiece (vase,
# candle, water bottle) stands at the back. `gopla arrange` with
# data/demo/arrange-dinner.yaml sets a place in front of it.
support: { size: [1.2, 0.8], colour: [176, 140, 100] }
objects:
  - { id: 2, class: vase,   position: [0.00, 0.22],  yaw: 0.0, size: [0.12, 0.12, 0.28], colour: purple }
  - { id: 3, class: candle, position: [-0.20, 0.20], yaw: 0.0, size: [0.07, 0.07, 0.15], colour: white }
  - { id: 4, class: bottle, position: [0.25, 0.24],  yaw: 0.0, size: [0.08, 0.08, 0.30], colour: green }
