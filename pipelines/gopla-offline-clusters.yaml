# The offline pipeline for unlabelled RGB-D: the support plane is removed and
# the objects found by Euclidean clustering (class names from an optional hint
# file, else "object"; colours name them: "the blue object").
gopla: 1
extends: gopla-offline.yaml
name: gopla-offline-clusters
stages:
  - id: detect
    plugin: euclidean_clusters
    params: { cluster_tolerance: 0.02, min_points: 100 }
