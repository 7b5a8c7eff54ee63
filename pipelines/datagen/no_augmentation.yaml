# Ablation D1 of the paper: the demonstrations re-rendered -- new cameras,
# colours, shape instances and objects to place -- without crossover or
# mutation, so the data set holds only the human arrangements themselves.
gopla: 1
extends: gopla.yaml
name: datagen-no-augmentation
stages:
  - id: source
    params: { donors: 0 }
  - id: augment
    remove: true
