# The paper's data generator (GOPLA §III-C): human demonstrations, scene-graph
# crossover and mutation, asset and colour variation, collision refinement,
# a sampled camera, rendering with depth noise, ground-truth labels.
#   build/bin/gopla datagen --pipeline pipelines/datagen/gopla.yaml --out /tmp/d --samples 200 --seed 1
# Ablations: no_augmentation.yaml (D1), random_clutter.yaml (D2).
gopla: 1
name: datagen-gopla
description: demonstrations + crossover + mutation + refinement + orbit camera + labels
sources: { job: gopla.datagen.Job }   # gopla datagen hands each run one sample's job
stages:
  - id: source
    kind: layout_source
    plugin: demonstrations
    # 4 donors: a category-matched edge pair is rare between two scenes (1 donor: 6 % of samples crossed, 4: 16 %)
    params: { index: ../../data/demos/index.yaml, split: train, donors: 4 }
  - id: augment
    kind: augmenter
    plugin: genetic
    params: { crossover_probability: 0.5, mutation_probability: 0.1, tau_p: 0.75 }
  - id: assets
    kind: asset_sampler
    plugin: assets
    params: { shapes: 16, hue: 0.04, saturation: 0.15, value: 0.2 }
  - id: refine
    kind: refiner
    plugin: refine_collisions
    # Coarser fields than the library's defaults (voxel 5 mm, truncation 0.04), measured on seed 3:
    # truncation 0.02: 5x faster, the same fixes (40 samples: 7 of 7 objects freed, none dropped);
    # voxel 6 mm: refine 50 -> 33 ms per sample, 11 drops instead of 13 (100 samples, 61 objects colliding).
    params: { steps: 10, passes: 3, truncation: 0.02, voxel_size: 0.006, min_objects: 3 }
  - id: camera
    kind: camera_sampler
    plugin: orbit_camera
    params: { distance: [0.8, 1.1], elevation_deg: [35, 60], azimuth_deg: [-20, 20] }
  - id: label
    kind: labeller
    plugin: placement_labels
    params: { gap_limit: 0.25, subsets: 3, max_subset_size: 3, instructions_per_subset: 2, depth_noise: true }
