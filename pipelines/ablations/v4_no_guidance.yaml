# Ablation V4 of the paper (no test-time guidance) on the offline pipeline:
# the hypotheses are not refined (refine: 0) and the guidance costs
# (affordance, TSDF collision) are removed; candidates are ranked by the
# support and workspace terms only. The exact check is off
# (exact_check: false): the paper's planner has none and its ablations are
# measured without one, so the best-ranked pose is returned even when it
# collides.
gopla: 1
extends: ../gopla-offline.yaml
name: v4-no-guidance
stages:
  - id: plan
    params: { refine: 0, exact_check: false }
    costs:
      - { id: affordance, remove: true }
      - { id: tsdf_collision, remove: true }
