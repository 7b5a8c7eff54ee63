# Ablation V3 of the paper (no planner) on the offline pipeline: poses are
# drawn straight from the coarse affordance map and ranked by its activation;
# no refinement, no guidance (the cost terms are still evaluated, for the
# report only). The exact check is off (exact_check: false): the paper's
# planner has none and its ablations are measured without one, so the
# best-ranked pose is returned even when it collides.
gopla: 1
extends: ../gopla-offline.yaml
name: v3-no-planner
stages:
  - id: plan
    plugin: affordance_sampler
    params: { hypotheses: 80, keep: 10, exact_check: false }
