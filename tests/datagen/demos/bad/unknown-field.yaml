# Deliberately broken demo (tests/datagen/demos): an object field the format does not have (a schema error).
support: { size: [1.0, 0.6] }
objects:
  - { id: 2, class: plate,  position: [0.00, -0.10], size: [0.25, 0.25, 0.02] }
  - { id: 3, class: fork,   position: [-0.16, -0.10], size: [0.025, 0.19, 0.015] }
  - { id: 4, class: knife,  position: [0.16, -0.10], size: [0.02, 0.22, 0.012] }
  - { id: 5, class: glass,  position: [0.20, 0.10],  size: [0.07, 0.07, 0.12], weight: 0.2 }
  - { id: 6, class: bottle, position: [0.35, 0.20],  size: [0.08, 0.08, 0.30] }
