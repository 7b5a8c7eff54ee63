# A right-handed office desk, 1.2 m × 0.7 m, seen from the chair (y away from
# the viewer, x to the right). Sizes in metres: x, y, z.
support: { size: [1.2, 0.7] }
objects:
  - { id: 1, class: monitor,  position: [0.00, 0.25],  yaw: 0.0, size: [0.50, 0.15, 0.40] }
  - { id: 2, class: keyboard, position: [0.00, -0.05], yaw: 0.0, size: [0.40, 0.14, 0.03] }
  - { id: 3, class: mouse,    position: [0.30, -0.05], yaw: 0.0, size: [0.07, 0.11, 0.04] }
  - { id: 4, class: book,     position: [-0.42, 0.18], yaw: 0.3, size: [0.17, 0.24, 0.04], colour: blue }
  - { id: 5, class: phone,    position: [-0.35, -0.15], yaw: 0.0, size: [0.08, 0.16, 0.01] }
