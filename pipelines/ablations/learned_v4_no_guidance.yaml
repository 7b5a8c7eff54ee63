# Ablation V4 of the paper (w/o test-time guidance) on the learned pipeline:
# the diffusion planner samples without the cost gradient (guidance: false),
# and the guidance costs (affordance, TSDF collision) are removed, so they do
# not pick among the samples either; candidates are ranked by the support and
# workspace terms only. The exact check is off (exact_check: false): the
# paper's planner has none and its ablations are measured without one, so the
# best-ranked pose is returned even when it collides.
gopla: 1
extends: ../gopla.yaml
name: learned-v4-no-guidance
stages:
  - id: plan
    params: { guidance: false, exact_check: false }
    costs:
      - { id: affordance, remove: true }
      - { id: tsdf_collision, remove: true }
