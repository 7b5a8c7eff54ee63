gopla: 1
stages:
  - id: t
    kind: detector
    plugin: typed
    params:
      seed: 1
      flag: true
      count: 4
      ratio: 0.5
      label: "cup"
      model: weights/m.bin
      mode: accurate
      weights: [1, 2.5]
      sizes: [3]
      names: [a, "b"]
