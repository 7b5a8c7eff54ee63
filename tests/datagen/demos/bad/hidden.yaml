# Deliberately broken demo (tests/datagen/demos): a pen right behind the monitor, where the camera cannot see it.
support: { size: [1.2, 0.8] }
objects:
  - { id: 2, class: monitor,  position: [0.00, 0.20],  yaw: 0.0, size: [0.60, 0.15, 0.45] }
  - { id: 3, class: keyboard, position: [0.00, -0.12], yaw: 0.0, size: [0.44, 0.14, 0.03] }
  - { id: 4, class: mouse,    position: [0.30, -0.12], yaw: 0.0, size: [0.065, 0.11, 0.04] }
  - { id: 5, class: mug,      position: [0.45, 0.10],  yaw: 0.0, size: [0.12, 0.09, 0.10] }
  - { id: 9, class: pen,      position: [0.00, 0.33],  yaw: 1.5708, size: [0.012, 0.14, 0.012] }
