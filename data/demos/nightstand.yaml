# Nightstand, 0.5 m x 0.4 m, to the right of the bed (the bed is on the
# viewer's left).
# Habits: the lamp at the back on the side away from the bed; the alarm clock
# back-left, facing the bed; the book on the bed side with the glasses case
# on it; the phone and the glass of water at the front within reach from the
# pillow.
support: { size: [0.50, 0.40], colour: [140, 95, 60] }
camera: { eye: [0.0, -0.55, 0.55], target: [0.0, 0.02, 0.05] }
objects:
  - { id: 2, class: lamp,         position: [0.13, 0.09],   yaw: 0.0, size: [0.20, 0.20, 0.42], colour: white }
  - { id: 3, class: clock,        position: [-0.13, 0.15],  yaw: 0.3, size: [0.11, 0.06, 0.11], colour: red }
  - { id: 4, class: book,         position: [-0.12, -0.06], yaw: 0.2, size: [0.15, 0.22, 0.03], colour: blue }
  - { id: 5, class: glasses case, position: [-0.12, -0.05], yaw: 0.2, size: [0.155, 0.06, 0.04], colour: black, on: 4 }
  - { id: 6, class: phone,        position: [0.05, -0.12],  yaw: 0.0, size: [0.072, 0.147, 0.008] }
  - { id: 7, class: glass,        position: [0.18, -0.11],  yaw: 0.0, size: [0.07, 0.07, 0.12] }
