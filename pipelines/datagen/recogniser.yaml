# Training scenes of the category recogniser (docs/training.md): every
# procedural category in equal measure, packed closer than the clutter
# ablation so that objects touch and hide each other as on real desks, with
# a third of the boxes, books and cases resting on another face (flat or on
# their edge, as people leave them), seen by the same orbit camera and
# assets as gopla.yaml, with the depth noise's axial error shared over the
# sensor's 9x9 matching block (depth_noise_correlation: 4; docs/datagen.md).
#   build/bin/gopla datagen --pipeline pipelines/datagen/recogniser.yaml --out rec-data --samples 3000 --seed 1
gopla: 1
extends: random_clutter.yaml
name: datagen-recogniser
stages:
  - id: source
    params: { objects: [6, 14], support_x: [0.6, 1.2], support_y: [0.45, 0.8], clearance: 0.002, lying: 0.35 }
  - id: label
    params: { depth_noise_correlation: 4 }
