# Deliberately broken demo (tests/datagen/demos): a category the procedural library does not have.
support: { size: [1.0, 0.6] }
objects:
  - { id: 2, class: mug,      position: [0.30, 0.00],  size: [0.12, 0.09, 0.10] }
  - { id: 3, class: plate,    position: [0.00, -0.10], size: [0.25, 0.25, 0.02] }
  - { id: 4, class: spaceship, position: [-0.30, 0.10] }
  - { id: 5, class: fork,     position: [-0.16, -0.10], size: [0.025, 0.19, 0.015] }
  - { id: 6, class: knife,    position: [0.16, -0.10], size: [0.02, 0.22, 0.012] }
