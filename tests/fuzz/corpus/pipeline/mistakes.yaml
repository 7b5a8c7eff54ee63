gopla: 2
author: me
stages:
  - id: detect
    kind: detecter
    plugin: boxs
    params: { cuont: x, count: 1.5 }
  - id: detect
    kind: cost
  - { id: a, kind: detector, plugin: refine, inputs: { previous: b } }
  - { id: b, kind: detector, plugin: refine, inputs: { previous: a } }
  - id: plan
    kind: planner
    plugin: grid
    costs: [{ plugin: nothing, weight: -1 }, distance, { weight: .inf }]
