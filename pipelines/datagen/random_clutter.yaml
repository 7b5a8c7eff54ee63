# Ablation D2 of the paper (ClutterGen-like): objects of random categories
# dropped at random collision-free places on a random table, no arrangement
# semantics; then the same assets, camera and labels as gopla.yaml.
gopla: 1
extends: gopla.yaml
name: datagen-random-clutter
stages:
  - id: source
    plugin: random_clutter
    params: { objects: [5, 12], support_x: [0.8, 1.6], support_y: [0.5, 0.9] }
  - id: augment
    remove: true
