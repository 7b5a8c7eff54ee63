# Ablation of the demo: the same graph without the footprint-overlap cost, so
# the planner follows the affordance map alone.
gopla: 1
extends: ../demo.yaml
name: demo-no-collision
stages:
  - id: plan
    costs:
      - { id: footprint_overlap, remove: true }
