# Benchmark split Syn. Hard (GOPLA §IV-A; docs/datagen.md "Benchmark splits"):
# scenes made from the four held-out TEST demonstrations only (office-desk-left,
# dining-for-two, nightstand, bar-counter; crossover donors from the same split),
# 8-12 objects in the scene shown (9-13 in the layout, one of them the object to
# place), packed towards the table centre and filled up with more objects of the
# scene's categories: free space is scarce, a placement that ignores the geometry
# collides often.
# One case per sample: instruction 0 with the plans of subset 0.
#   build/bin/gopla datagen --pipeline pipelines/bench/syn-hard.yaml --out DIR --samples 100 --seed 1
gopla: 1
extends: ../datagen/gopla.yaml
name: bench-syn-hard
description: benchmark split Syn. Hard -- test demonstrations, 8-12 objects shown, dense
stages:
  - id: source
    params: { split: test }       # crossover donors are drawn from the same split
  - id: assets
    inputs: { scene: density }
  - id: refine
    params: { min_objects: 9 }    # drops never leave fewer than 8 objects shown
  - id: label
    params: { subsets: 1, max_subset_size: 3, instructions_per_subset: 1, gap_limit: 0.20, distinct_anchors: true }
    # gap_limit = the PA gap: the truth satisfies every plan; distinct_anchors: no ambiguous "the glass"
  - id: density                   # appended: wired between augment and assets by `inputs`
    kind: augmenter
    plugin: density
    inputs: { scene: augment }
    # Measured (40 samples, seed 1): mean gap to the nearest neighbour 0.012 m (syn-easy 0.10); 57 % of
    # random poses of the object within 0.15 m of its ground truth collide (exact FCL; syn-easy 25 %).
    # clearance -0.02 (additions may overlap by 2 cm, the refiner pushes them apart) rather than 0: 16
    # retries instead of 23, and the nightstand (0.5 x 0.4 m, 48 % covered by its own 6 objects) can hold
    # 9 objects in 5 of 40 samples instead of none.
    params: { objects: [9, 13], spread: [0.5, 0.75], near: 0.05, clearance: -0.02 }
