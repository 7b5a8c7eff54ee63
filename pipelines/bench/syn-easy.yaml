# Benchmark split Syn. Easy (GOPLA §IV-A; docs/datagen.md "Benchmark splits"):
# scenes made from the four held-out TEST demonstrations only (office-desk-left,
# dining-for-two, nightstand, bar-counter; crossover donors from the same split),
# 5-8 objects in the scene shown (6-9 in the layout, one of them the object to
# place), spread out a little, new objects kept well clear of the others: free
# space is plentiful and the human arrangement stays recognisable.
# One case per sample: instruction 0 with the plans of subset 0.
#   build/bin/gopla datagen --pipeline pipelines/bench/syn-easy.yaml --out DIR --samples 100 --seed 1
gopla: 1
extends: ../datagen/gopla.yaml
name: bench-syn-easy
description: benchmark split Syn. Easy -- test demonstrations, 5-8 objects shown, sparse
stages:
  - id: source
    params: { split: test }       # crossover donors are drawn from the same split
  - id: assets
    inputs: { scene: density }
  - id: refine
    params: { min_objects: 6 }    # drops never leave fewer than 5 objects shown
  - id: label
    params: { subsets: 1, max_subset_size: 2, instructions_per_subset: 1, gap_limit: 0.20, distinct_anchors: true }
    # gap_limit = the PA gap: the truth satisfies every plan; distinct_anchors: no ambiguous "the glass"
  - id: density                   # appended: wired between augment and assets by `inputs`
    kind: augmenter
    plugin: density
    inputs: { scene: augment }
    # Measured (40 samples, seed 1): mean gap to the nearest neighbour 0.10 m (the four demos: 0.03-0.06),
    # 22 % of the table covered (the nightstand alone 42 %: its 6 objects cannot be thinned below 5 shown).
    params: { objects: [6, 9], spread: [1.1, 1.4], clearance: 0.05 }
