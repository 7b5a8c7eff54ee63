# Kitchen breakfast table, 1.0 m x 0.7 m, cereal breakfast for one at the
# near edge.
# Habits: the cereal bowl in front of the eater with the spoon to its right;
# the cereal box and the milk carton behind the bowl, poured with the right
# hand; the orange-juice glass to the right; fruit (an orange, a pear) in the
# middle; the jam jar and a plate for toast on the left.
support: { size: [1.0, 0.7], colour: [220, 200, 170] }
objects:
  - { id: 2,  class: bowl,        position: [0.00, -0.20],  yaw: 0.0, size: [0.16, 0.16, 0.07], colour: white }
  - { id: 3,  class: spoon,       position: [0.14, -0.20],  yaw: 0.0, size: [0.04, 0.17, 0.02], colour: grey }
  - { id: 4,  class: cereal box,  position: [0.05, 0.20],   yaw: 0.0, size: [0.26, 0.08, 0.34], colour: yellow }
  - { id: 5,  class: milk carton, position: [0.28, 0.10],   yaw: 0.0, size: [0.08, 0.08, 0.24], colour: white }
  - { id: 6,  class: glass,       position: [0.27, -0.12],  yaw: 0.0, size: [0.07, 0.07, 0.13], colour: orange }
  - { id: 7,  class: orange,      position: [-0.10, 0.05],  yaw: 0.0, size: [0.08, 0.08, 0.08] }
  - { id: 8,  class: pear,        position: [0.03, 0.04],   yaw: 0.0, size: [0.07, 0.07, 0.10] }
  - { id: 9,  class: plate,       position: [-0.30, -0.15], yaw: 0.0, size: [0.20, 0.20, 0.02], colour: white }
  - { id: 10, class: knife,       position: [-0.30, -0.15], yaw: 0.8, size: [0.018, 0.19, 0.01], colour: grey, on: 9 }
  - { id: 11, class: jar,         position: [-0.32, 0.12],  yaw: 0.0, size: [0.07, 0.07, 0.09], colour: red }
