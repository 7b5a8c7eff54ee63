# Living-room TV sideboard top, 1.6 m x 0.45 m, the TV on the wall above it.
# Habits: the speakers at both ends, symmetric about the middle; DVD boxes
# and CD cases standing upright in a row, spines to the viewer, on the left;
# the remote at the front in the middle where it is found; a plant and a
# candle decorating the right; the clock by the right speaker.
support: { size: [1.6, 0.45], colour: [245, 245, 240] }
camera: { eye: [0.0, -1.00, 0.70], target: [0.0, 0.0, 0.05], fx: 470 }
objects:
  - { id: 2,  class: speaker,   position: [-0.68, 0.08],  yaw: 0.0 }
  - { id: 3,  class: speaker,   position: [0.68, 0.08],   yaw: 0.0 }
  - { id: 4,  class: dvd box,   position: [-0.45, 0.10],  yaw: 0.0, size: [0.135, 0.015, 0.19], colour: blue }
  - { id: 5,  class: dvd box,   position: [-0.45, 0.135], yaw: 0.0, size: [0.135, 0.015, 0.19], colour: red }
  - { id: 6,  class: dvd box,   position: [-0.45, 0.17],  yaw: 0.0, size: [0.135, 0.015, 0.19], colour: black }
  - { id: 7,  class: cd case,   position: [-0.28, 0.12],  yaw: 0.0, size: [0.142, 0.011, 0.125] }
  - { id: 8,  class: cd case,   position: [-0.28, 0.15],  yaw: 0.0, size: [0.142, 0.011, 0.125] }
  - { id: 9,  class: remote,    position: [0.00, -0.10],  yaw: 0.0, size: [0.05, 0.20, 0.025], colour: black }
  - { id: 10, class: plant pot, position: [0.30, 0.10],   yaw: 0.0, size: [0.18, 0.18, 0.19], colour: green }
  - { id: 11, class: candle,    position: [0.10, 0.10],   yaw: 0.0, size: [0.08, 0.08, 0.15], colour: white }
  - { id: 12, class: clock,     position: [0.48, 0.10],   yaw: 0.0, size: [0.15, 0.07, 0.15], colour: black }
