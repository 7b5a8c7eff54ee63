# Student's study desk, 1.0 m x 0.6 m, with a laptop (right-handed student).
# Habits: the laptop pushed back from the edge to leave room for writing in
# front; the notebook front-left, turned a little anticlockwise, the pen on its
# right; the mouse right of the laptop; the mug and a glass of water on the
# right, out of the way of the papers; the textbook open on the left; the phone
# face down between notes and mouse.
support: { size: [1.0, 0.6], colour: [210, 190, 160] }
objects:
  - { id: 2, class: laptop,   position: [0.05, 0.13],   yaw: 0.0, size: [0.34, 0.24, 0.23], colour: grey }
  - { id: 3, class: notebook, position: [-0.15, -0.17], yaw: 0.2, size: [0.15, 0.21, 0.01], colour: green }
  - { id: 4, class: pen,      position: [-0.02, -0.17], yaw: 0.2, size: [0.011, 0.14, 0.011], colour: blue }
  - { id: 5, class: mouse,    position: [0.32, -0.08],  yaw: 0.0, size: [0.06, 0.10, 0.035], colour: black }
  - { id: 6, class: mug,      position: [0.38, 0.14],   yaw: 0.4, size: [0.12, 0.09, 0.10], colour: orange }
  - { id: 7, class: book,     position: [-0.36, 0.13],  yaw: 0.1, size: [0.19, 0.25, 0.035], colour: red }
  - { id: 8, class: phone,    position: [0.17, -0.20],  yaw: 0.0, size: [0.072, 0.147, 0.008] }
  - { id: 9, class: glass,    position: [0.42, -0.18],  yaw: 0.0, size: [0.07, 0.07, 0.12] }
