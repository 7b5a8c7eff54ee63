# Deliberately broken demo (tests/datagen/demos): a phone resting on a mug, a category that holds nothing on top.
support: { size: [1.0, 0.6] }
objects:
  - { id: 2, class: plate,  position: [0.00, -0.10], size: [0.25, 0.25, 0.02] }
  - { id: 3, class: mug,    position: [-0.30, 0.15], size: [0.12, 0.09, 0.10] }
  - { id: 4, class: phone,  position: [-0.30, 0.15], size: [0.075, 0.15, 0.008], on: 3 }
  - { id: 5, class: knife,  position: [0.16, -0.10], size: [0.02, 0.22, 0.012] }
  - { id: 6, class: bottle, position: [0.35, 0.20],  size: [0.08, 0.08, 0.30] }
