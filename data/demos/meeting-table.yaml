# Meeting-room table, 2.0 m x 1.0 m, three people: two on the near side, one
# across the table on the far side.
# Habits: the conference speakerphone in the very centre, equally far from
# everyone; each person's things in front of their own seat -- a laptop and a
# water glass (left seat), a notebook with the pen on its right and a mug to
# the right (right seat), the far person's laptop turned to face them; water
# bottles shared in the middle; the far person's phone by their laptop; the
# projector remote near the near-left seat.
support: { size: [2.0, 1.0], colour: [210, 200, 185] }
camera: { eye: [0.0, -1.25, 1.05], target: [0.0, 0.05, 0.0], fx: 430 }
objects:
  - { id: 2,  class: speaker,  position: [0.00, 0.00],   yaw: 0.0,    size: [0.14, 0.14, 0.12], colour: black }
  - { id: 3,  class: laptop,   position: [-0.50, -0.27], yaw: 0.0,    size: [0.33, 0.23, 0.22], colour: grey }
  - { id: 4,  class: glass,    position: [-0.25, -0.10], yaw: 0.0,    size: [0.075, 0.075, 0.12] }
  - { id: 5,  class: notebook, position: [0.45, -0.30],  yaw: 0.1,    size: [0.18, 0.25, 0.012], colour: black }
  - { id: 6,  class: pen,      position: [0.59, -0.30],  yaw: 0.1,    size: [0.012, 0.145, 0.012], colour: blue }
  - { id: 7,  class: mug,      position: [0.76, -0.20],  yaw: 0.3,    size: [0.12, 0.09, 0.10], colour: white }
  - { id: 8,  class: laptop,   position: [0.50, 0.27],   yaw: 3.1416, size: [0.36, 0.25, 0.25], colour: black }
  - { id: 9,  class: phone,    position: [0.22, 0.33],   yaw: 3.1416, size: [0.075, 0.16, 0.009] }
  - { id: 10, class: bottle,   position: [0.20, 0.05],   yaw: 0.0,    size: [0.07, 0.07, 0.24], colour: blue }
  - { id: 11, class: bottle,   position: [-0.20, 0.12],  yaw: 0.0,    size: [0.07, 0.07, 0.24], colour: blue }
  - { id: 12, class: remote,   position: [-0.78, 0.05],  yaw: 0.3,    size: [0.05, 0.18, 0.025], colour: grey }
