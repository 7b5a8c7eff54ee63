# Ablation V3 of the paper on the offline pipeline: no planner search; poses
# are drawn straight from the coarse affordance map and ranked by it (the cost
# terms are still evaluated, for the report). The exact collision check stays.
gopla: 1
extends: ../gopla-offline.yaml
name: offline-affordance-sampler
stages:
  - id: plan
    plugin: affordance_sampler
    params: { hypotheses: 80, keep: 10 }
