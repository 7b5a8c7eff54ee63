# Bar counter, 1.8 m x 0.45 m, seen from the guests' side.
# Habits: the liquor bottles in a row at the back by the bartender's side,
# the open wine bottle with them; the guests' wine glasses and tumbler at the
# front edge, in front of each stool; the bowl of nuts and a candle between
# guests; a soda can and a phone at the guests' edge.
support: { size: [1.8, 0.45], colour: [80, 45, 30] }
camera: { eye: [0.0, -0.85, 0.65], target: [0.0, 0.0, 0.05], fx: 330 }
objects:
  - { id: 2,  class: bottle,     position: [-0.70, 0.13],  yaw: 0.0, size: [0.08, 0.08, 0.30], colour: brown }
  - { id: 3,  class: bottle,     position: [-0.58, 0.13],  yaw: 0.0, size: [0.08, 0.08, 0.30], colour: green }
  - { id: 4,  class: bottle,     position: [-0.46, 0.13],  yaw: 0.0, size: [0.08, 0.08, 0.28] }
  - { id: 5,  class: bottle,     position: [-0.05, 0.13],  yaw: 0.0, size: [0.08, 0.08, 0.31], colour: [90, 20, 40] }
  - { id: 6,  class: wine glass, position: [-0.15, -0.05], yaw: 0.0, size: [0.085, 0.085, 0.21] }
  - { id: 7,  class: wine glass, position: [0.05, -0.05],  yaw: 0.0, size: [0.085, 0.085, 0.21] }
  - { id: 8,  class: glass,      position: [0.30, -0.05],  yaw: 0.0, size: [0.08, 0.08, 0.13] }
  - { id: 9,  class: bowl,       position: [0.55, 0.00],   yaw: 0.0, size: [0.15, 0.15, 0.06], colour: white }
  - { id: 10, class: candle,     position: [0.20, 0.13],   yaw: 0.0, size: [0.07, 0.07, 0.12], colour: red }
  - { id: 11, class: can,        position: [0.75, -0.10],  yaw: 0.0, size: [0.066, 0.066, 0.115], colour: red }
  - { id: 12, class: phone,      position: [0.40, -0.14],  yaw: 0.0, size: [0.075, 0.155, 0.009] }
