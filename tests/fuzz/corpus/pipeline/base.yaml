gopla: 1
name: base
stages:
  - id: detect
    kind: detector
    plugin: boxes
    params: { count: 3 }
  - id: translate
    kind: translator
    plugin: rules
  - id: map
    kind: mapper
    plugin: field
  - id: plan
    kind: planner
    plugin: grid
    params: { hypotheses: 5 }
    costs:
      - { plugin: distance, weight: 2 }
      - { plugin: yaw, weight: 0.5 }
