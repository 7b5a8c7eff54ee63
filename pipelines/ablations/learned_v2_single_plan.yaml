# Ablation V2 of the paper (w/o the mid-level mapper's composition) on the
# learned pipeline: a single structured plan, the first of the translator's,
# is mapped (max_plans: 1), and the planner's multi-plan composition cost
# J_afford is removed (no `affordance` term): the diffusion planner is
# conditioned on the one plan's maps and guided by the collision, support and
# workspace terms only. The paper re-trains V2 for its input format; here the
# same checkpoints are used.
gopla: 1
extends: ../gopla.yaml
name: learned-v2-single-plan
stages:
  - id: map
    params: { max_plans: 1 }
  - id: plan
    costs:
      - { id: affordance, remove: true }
