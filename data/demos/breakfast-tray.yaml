# Breakfast tray (breakfast in bed), 0.5 m x 0.35 m.
# Habits: the plate on the left half with the butter knife resting on its
# right rim and the orange on it; the teacup on its saucer back-right, handle
# turned to the right hand; the teaspoon right of the saucer; the juice glass
# front-right, the jam jar between plate and saucer at the back -- everything
# kept inside the tray's rim and clear of each other so nothing spills.
support: { size: [0.50, 0.35], colour: [200, 170, 120] }
camera: { eye: [0.0, -0.42, 0.45], target: [0.0, 0.0, 0.0] }
objects:
  - { id: 2, class: plate,  position: [-0.11, -0.02], yaw: 0.0, size: [0.20, 0.20, 0.02], colour: white }
  - { id: 3, class: orange, position: [-0.14, -0.02], yaw: 0.0, size: [0.075, 0.075, 0.075], on: 2 }
  - { id: 4, class: knife,  position: [-0.04, -0.02], yaw: 0.0, size: [0.018, 0.19, 0.01], colour: grey, on: 2 }
  - { id: 5, class: saucer, position: [0.12, 0.07],   yaw: 0.0, size: [0.14, 0.14, 0.015], colour: white }
  - { id: 6, class: teacup, position: [0.12, 0.07],   yaw: 0.0, size: [0.10, 0.085, 0.065], colour: white, on: 5 }
  - { id: 7, class: spoon,  position: [0.22, -0.05],  yaw: 0.0, size: [0.035, 0.15, 0.015], colour: grey }
  - { id: 8, class: glass,  position: [0.07, -0.10],  yaw: 0.0, size: [0.065, 0.065, 0.11], colour: orange }
  - { id: 9, class: jar,    position: [-0.05, 0.13],  yaw: 0.0, size: [0.07, 0.07, 0.09], colour: red }
