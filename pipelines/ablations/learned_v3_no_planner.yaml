# Ablation V3 of the paper (w/o the low-level diffusion planner) on the learned
# pipeline: the perceiver's maps stay, and poses are drawn straight from its
# coarse affordance map and ranked by its activation (affordance_sampler); no
# diffusion, no guidance (the cost terms are still evaluated, for the report
# only). The exact check is off (exact_check: false): the paper's planner has
# none and its ablations are measured without one, so the best-ranked pose is
# returned even when it collides.
gopla: 1
extends: ../gopla.yaml
name: learned-v3-no-planner
stages:
  - id: plan
    plugin: affordance_sampler
    params: { hypotheses: 80, keep: 10, exact_check: false }
