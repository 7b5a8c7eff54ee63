# The offline placement pipeline: no network, no trained weights.
#   build/bin/gopla place --pipeline pipelines/gopla-offline.yaml \
#     --scene SCENE_DIR_OR_PCD --object MESH_OR_CATEGORY --instruction "put the mug in front of the bowl"
# Ablations and baselines extend this file and swap stages by id (pipelines/ablations/*.yaml,
# pipelines/baselines/*.yaml).
gopla: 1
name: gopla-offline
description: ground-truth instances, rule-based translator, analytic relation field, sampling + NLopt planner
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
    plugin: relation_field
    params: { points: 2048, radius: 0.2, clusters: 2 }
  - id: plan
    kind: planner
    plugin: sampling
    params: { hypotheses: 80, refine: 16, max_evaluations: 40, optimizer: lbfgs, keep: 10 }
    costs:
      - { plugin: affordance, weight: 500 }        # paper: lambda_a = 500
      - { plugin: tsdf_collision, weight: 1000 }   # paper: lambda_c = 1000
      - { plugin: support, weight: 1000 }
      - { plugin: workspace, weight: 100 }
