#set detect.count=7
#set plan.costs.distance.weight=5
#set plan.costs.extra.plugin=yaw
#set detect.plugin=spin
gopla: 1
stages:
  - { id: detect, kind: detector, plugin: boxes }
  - { id: translate, kind: translator, plugin: rules }
  - { id: map, kind: mapper, plugin: field }
  - id: plan
    kind: planner
    plugin: grid
    costs:
      - { id: d, plugin: distance, enabled: false, params: { scale: 2 } }
