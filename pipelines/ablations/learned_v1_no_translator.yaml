# Ablation V1 of the paper (w/o the high-level translator) on the learned
# pipeline: no plans are made. The mapper is the same network retrained with
# `condition: instruction` (models/mapper_v1.pt, models/README.md): it reads
# the raw instruction's words and the scene with the detected objects'
# categories on its points, and gives one affordance map. As in the paper,
# the compositional guidance J_afford is dropped (no `affordance` term); the
# diffusion planner and its collision, support and workspace guidance stay.
gopla: 1
extends: ../gopla.yaml
name: learned-v1-no-translator
description: ground-truth instances, no translator, the perceiver mapper on the raw instruction, guided diffusion planner
stages:
  - id: translate
    remove: true
  - id: map
    params: { checkpoint: models/mapper_v1.pt }
  - id: plan
    costs:
      - { id: affordance, remove: true }
