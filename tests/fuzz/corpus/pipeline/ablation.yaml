gopla: 1
extends: base.yaml
stages:
  - { id: map, remove: true }
  - id: plan
    plugin: grid
    costs:
      - { id: yaw, remove: true }
