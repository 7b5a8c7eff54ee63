# The segments the recogniser learns from (`gopla train recogniser
# --segments`, docs/training.md): gopla-real.yaml's detector without its
# recogniser (the one being trained) and nothing after it. Each segment of a
# generated scene is matched to the scene's truth: a whole object (IoU >= 0.5)
# teaches its category, any other segment (a fragment, a merge) teaches
# "object".
gopla: 1
extends: ../gopla-offline-lccp.yaml
name: recogniser-segments
stages:
  - id: translate
    remove: true
  - id: map
    remove: true
  - id: plan
    remove: true
