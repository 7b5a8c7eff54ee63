# Deliberately broken demo (tests/datagen/demos): three objects, a demonstration needs 5 to 14 (a schema error).
support: { size: [1.0, 0.6] }
objects:
  - { id: 2, class: plate,  position: [0.00, -0.10], size: [0.25, 0.25, 0.02] }
  - { id: 3, class: fork,   position: [-0.16, -0.10], size: [0.025, 0.19, 0.015] }
  - { id: 4, class: knife,  position: [0.16, -0.10], size: [0.02, 0.22, 0.012] }
