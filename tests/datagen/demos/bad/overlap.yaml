# Deliberately broken demo (tests/datagen/demos): the mug stands inside the plate's footprint without resting on it.
support: { size: [1.0, 0.6] }
objects:
  - { id: 2, class: plate,  position: [0.00, -0.10], size: [0.25, 0.25, 0.02] }
  - { id: 3, class: mug,    position: [0.10, -0.05], size: [0.12, 0.09, 0.10] }
  - { id: 4, class: fork,   position: [-0.16, -0.10], size: [0.025, 0.19, 0.015] }
  - { id: 5, class: knife,  position: [0.16, -0.10], size: [0.02, 0.22, 0.012] }
  - { id: 6, class: bottle, position: [0.30, 0.20],  size: [0.08, 0.08, 0.30] }
