# The learned placement pipeline of the paper: the offline detector and
# translator, then the learned mid and low levels (core/nn): the `perceiver`
# spatial mapper (g_aff, paper §III-B) and the `diffusion` planner (g_act,
# §III-D) guided at test time by the cost terms (eq. 4).
#   build/bin/gopla place --pipeline pipelines/gopla.yaml \
#     --scene SCENE_DIR_OR_PCD --object MESH_OR_CATEGORY --instruction "put the mug in front of the bowl"
# It needs the trained checkpoints models/mapper.pt and models/planner.pt
# (`gopla train mapper|planner`; a relative path is looked up in the current
# directory, $GOPLA_MODELS_DIR, then the source tree), or
#   --set map.checkpoint=FILE --set plan.checkpoint=FILE
# The learned ablations extend this file (pipelines/ablations/learned_*.yaml).
gopla: 1
name: gopla
description: ground-truth instances, rule-based translator, learned perceiver mapper, guided diffusion planner
stages:
  - id: detect
    kind: detector
    plugin: gt_instances
    params: { min_points: 30 }
  - id: translate
    kind: translator
    plugin: rule_based
  - id: map
    kind: mapper
    plugin: perceiver
    params: { checkpoint: models/mapper.pt, points: 2048, clusters: 2 }
  - id: plan
    kind: planner
    plugin: diffusion
    params: { checkpoint: models/planner.pt, hypotheses: 80, steps: 10, guidance: true, keep: 10 }
    costs:                                         # the guidance J of eq. 4, and the ranking
      - { plugin: affordance, weight: 500 }        # paper: lambda_a = 500
      - { plugin: tsdf_collision, weight: 1000 }   # paper: lambda_c = 1000
      - { plugin: support, weight: 1000 }
      - { plugin: workspace, weight: 100 }
