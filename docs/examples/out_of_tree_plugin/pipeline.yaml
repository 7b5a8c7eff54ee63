# The bundled example plugins with two plugins of this project: the
# `handedness` translator and the `edge_clearance` cost term.
#
#   export GOPLA_PLUGIN_PATH=$PWD/build/plugins
#   gopla validate pipeline.yaml
#   gopla run pipeline.yaml --request request.yaml
gopla: 1
name: handedness-demo
description: place the object on the person's hand side of the keyboard, away from the desk's edge
stages:
  - id: detect
    kind: detector
    plugin: tabletop_yaml          # bundled (examples.so)
  - id: translate
    kind: translator
    plugin: handedness             # this project (handedness.so)
    params: { anchor: keyboard, diagonal: false }
  - id: map
    kind: mapper
    plugin: grid_field             # bundled
    params: { spacing: 0.02, gap: 0.05 }
  - id: plan
    kind: planner
    plugin: grid_search            # bundled
    params: { hypotheses: 80, yaws: 4, keep: 5 }
    costs:
      - { plugin: affordance_at_pose, weight: 500 }                               # bundled
      - { plugin: footprint_overlap, weight: 1000 }                       # bundled
      - { plugin: edge_clearance, weight: 200, params: { margin: 0.05 } } # this project
