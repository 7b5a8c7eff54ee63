# Baseline: the paper's MLLM-box protocol without the network. The planner
# puts an axis-aligned 0.20 m box where the plans point (beyond the anchor
# along the relation) and returns the first of five random poses in it: no
# geometry, no collision reasoning, no exact check. The cost terms are
# removed: the baseline has no guidance. The map stage still runs (the
# planner's input), its map is not read.
gopla: 1
extends: ../gopla-offline.yaml
name: baseline-box-sampler
description: ground-truth instances, rule-based translator, the MLLM-box baseline planner (5 random points in a box)
stages:
  - id: plan
    plugin: box_sampler
    params: { points: 5, box_size: 0.2, margin: 0.1, seed: 0 }
    costs:
      - { id: affordance, remove: true }
      - { id: tsdf_collision, remove: true }
      - { id: support, remove: true }
      - { id: workspace, remove: true }
