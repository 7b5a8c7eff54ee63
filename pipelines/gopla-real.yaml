# The offline stack on unlabelled RGB-D frames, as a robot gets them: no
# network, no labels. The support plane is removed, the points above it cut
# into convex segments (supervoxels + LCCP) and each segment named by the
# category recogniser trained on generated scenes only: four members of one
# recipe trained with seeds 1-4 (models/recogniser*.pt, models/README.md),
# their probabilities averaged, because one training seed alone moved the
# real SR by 9 to 15 points; a segment it is unsure of stays "object" with its
# guesses and colour, and the translator matches an instruction's words
# against every guess: where no segment is named as the category asked for,
# the segments whose guesses give it at least 1 % stand for it (least_guess,
# chosen on generated scenes: syn-hard dev seed 1, SR 44 at 5 %, 48 at 1 %,
# 48 at 0.1 %; docs/results.md). A segment is named when its likeliest
# category scores at least 0.3 (min_score; 0.5 before): on generated scenes
# only (development seeds 1-2 and two recogniser development sets), top-1
# rose by 1.2 to 1.9 points on all four and SR stayed level or rose; 0.1
# and 0.2 named the same as 0.3 (docs/results.md).
# The support band is 6 mm (10 mm elsewhere), so that a fork, a phone or
# a pencil lying flat is an object: chosen on generated scenes (dev seed 1,
# syn-easy / syn-hard: 10 mm SR 56 / 49, segmentation F 0.70 / 0.72;
# 8 mm 60 / 48; 6 mm 60 / 55, F 0.73 / 0.77; 4 mm 21 / 35, the table's
# noise becomes objects; docs/results.md).
#   gopla place --pipeline pipelines/gopla-real.yaml --scene frame.pcd \
#     --object mug.obj --instruction "put the mug in front of the bowl"
gopla: 1
extends: gopla-offline-lccp.yaml
name: gopla-real
stages:
  - id: detect
    params: { recogniser: models/recogniser.pt,
              ensemble: [models/recogniser-2.pt, models/recogniser-3.pt, models/recogniser-4.pt],
              min_score: 0.3, top_k: 3, min_height: 0.006, distance_threshold: 0.006 }
  - id: translate
    params: { least_guess: 0.01 }
