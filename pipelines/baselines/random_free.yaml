# Baseline: a random collision-free spot on the support, no semantics. The
# planner draws 200 poses uniformly over the support's extent and returns the
# first that passes the exact check (1 cm against the scene cloud, footprint
# on the support); the plans and the affordance map are ignored. The cost
# terms are removed: the baseline has no guidance. The map stage still runs
# (the planner's input), its map is not read.
gopla: 1
extends: ../gopla-offline.yaml
name: baseline-random-free
description: ground-truth instances, rule-based translator, a random collision-free pose on the support
stages:
  - id: plan
    plugin: random_free
    params: { hypotheses: 200, seed: 0 }
    costs:
      - { id: affordance, remove: true }
      - { id: tsdf_collision, remove: true }
      - { id: support, remove: true }
      - { id: workspace, remove: true }
