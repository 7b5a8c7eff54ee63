# Ablation V4 of the paper on the offline pipeline: no test-time guidance.
# The hypotheses are not refined (refine: 0) and the guidance costs
# (affordance, TSDF collision) are removed: candidates are ranked by the
# support and workspace terms only, then checked exactly.
gopla: 1
extends: ../gopla-offline.yaml
name: offline-no-guidance
stages:
  - id: plan
    params: { refine: 0 }
    costs:
      - { id: affordance, remove: true }
      - { id: tsdf_collision, remove: true }
