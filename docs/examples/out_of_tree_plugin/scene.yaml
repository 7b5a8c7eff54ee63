# A left-hander's desk, 1.0 m x 0.6 m, in the tabletop_yaml format of the
# bundled example detector (metres; x to the right, y away from the viewer).
support: { size: [1.0, 0.6] }
objects:
  - { id: 1, class: monitor,  position: [0.05, 0.20],   size: [0.50, 0.15, 0.40] }
  - { id: 2, class: keyboard, position: [0.05, -0.10],  size: [0.40, 0.14, 0.03] }
  - { id: 3, class: mouse,    position: [-0.40, -0.10], size: [0.07, 0.11, 0.04] }
  - { id: 4, class: mug,      position: [0.38, -0.05],  size: [0.10, 0.10, 0.10] }
