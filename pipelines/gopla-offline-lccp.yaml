# The offline pipeline for unlabelled RGB-D with convexity segmentation: the
# support plane removed, the points above it cut into supervoxels and joined
# across convex edges only (PCL's LCCP), so that touching objects come apart
# where Euclidean clustering merges them. Classes as in gopla-offline-clusters.
gopla: 1
extends: gopla-offline-clusters.yaml
name: gopla-offline-lccp
stages:
  - id: detect
    plugin: euclidean_clusters
    params: { method: lccp, min_points: 100 }
