# Deliberately broken demo (tests/datagen/demos): the bottle stands partly off the table's right edge.
support: { size: [1.0, 0.6] }
objects:
  - { id: 2, class: mug,    position: [0.30, 0.00],  size: [0.12, 0.09, 0.10] }
  - { id: 3, class: plate,  position: [0.00, -0.10], size: [0.25, 0.25, 0.02] }
  - { id: 4, class: fork,   position: [-0.16, -0.10], size: [0.025, 0.19, 0.015] }
  - { id: 5, class: knife,  position: [0.16, -0.10], size: [0.02, 0.22, 0.012] }
  - { id: 6, class: bottle, position: [0.48, 0.20],  size: [0.08, 0.08, 0.30] }
