gopla: 1
stages:
  - id: last
    kind: detector
    plugin: refine
    inputs: { previous: middle.detections }
  - id: middle
    kind: detector
    plugin: refine
    inputs: [first]
  - id: first
    kind: detector
    plugin: refine
    inputs: [request]
  - id: translate
    kind: translator
    plugin: rules
    inputs: { detections: last, request: request }
