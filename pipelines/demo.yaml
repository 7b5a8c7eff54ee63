# The demo pipeline: the example plugins on a tabletop scene described in YAML.
# Run it with `make demo`, or:
#   build/bin/gopla run pipelines/demo.yaml --request data/demo/request.yaml
gopla: 1
name: demo-examples
description: keyword translator, grid affordance field and grid search over two cost terms
stages:
  - id: detect
    kind: detector
    plugin: tabletop_yaml
  - id: translate
    kind: translator
    plugin: keyword
  - id: map
    kind: mapper
    plugin: grid_field
    params: { spacing: 0.02, gap: 0.05 }
  - id: plan
    kind: planner
    plugin: grid_search
    params: { hypotheses: 80, yaws: 4, keep: 5 }
    costs:
      - { plugin: affordance_at_pose, weight: 500 }
      - { plugin: footprint_overlap, weight: 1000, params: { margin: 0.01 } }
