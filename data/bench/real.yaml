# The Real benchmark split of gopla: placement cases on the 19 mOSD frames.
# Read by `gopla bench --split real` (metrics in docs/benchmark.md); how the
# cases were written and checked: data/bench/README.md.
#
# The frames are not in this repository: `frame: test44` is
# ../shared/data/real/mosd/test44.pcd beside the checkout, with the class of
# every instance in ../shared/data/real/mosd/objects.yaml.
#
# Conventions
#   id           <frame>-NN, unique
#   object       ycb/<folder>: a YCB scan in ../shared/data/meshes/ycb/<folder>/mesh.obj;
#                otherwise a procedural category of data/categories.yaml
#   instruction  what the person says (plain English, anchors named by class)
#   plans        the ground truth: every plan must hold for the placed object.
#                anchor = instance id of the frame (PCD label / 10; 1 is the table),
#                relation = left right front behind left-front left-behind
#                right-front right-behind on, in the support frame of DESIGN §6
#                as a person behind the camera sees it: front = towards the camera,
#                behind = away from it, left/right as in the image.
#                "between A and B" is two plans: A towards B and B towards A
#                (each direction binned in 45-degree sectors from the footprint centres).
gopla_bench_cases: 1
split: real
colours: real_colours.yaml   # a person's colour names of every object (scores the detectors' colours)
cases:
  # test44: 2 tin, 3 cereal box, 6 canister
  - id: test44-01
    frame: test44
    object: bottle
    instruction: "Place the bottle to the right of the canister."
    plans: [{anchor: 6, relation: right}]
  - id: test44-02
    frame: test44
    object: ycb/orange
    instruction: "Set the orange behind and to the left of the tin."
    plans: [{anchor: 2, relation: left-behind}]
  - id: test44-03
    frame: test44
    object: phone
    instruction: "Could you put the phone in front of the canister, on its right?"
    plans: [{anchor: 6, relation: right-front}]
  - id: test44-04
    frame: test44
    object: can
    instruction: "Put the can behind the tin and to the left of the canister."
    plans: [{anchor: 2, relation: behind}, {anchor: 6, relation: left}]
  - id: test44-05
    frame: test44
    object: ycb/teacup
    instruction: "Place the teacup to the right of the flat cereal box."
    plans: [{anchor: 3, relation: right}]
  # test45: 3 can, 5 cereal box, 6 canister, 7 tin
  - id: test45-01
    frame: test45
    object: ycb/bowl
    instruction: "Leave the bowl behind and to the right of the tin."
    plans: [{anchor: 7, relation: right-behind}]
  - id: test45-02
    frame: test45
    object: ycb/pear
    instruction: "Place the pear to the right of the tin."
    plans: [{anchor: 7, relation: right}]
  - id: test45-03
    frame: test45
    object: glass
    instruction: "Put the glass in front of the right cereal box."
    plans: [{anchor: 5, relation: front}]
  - id: test45-04
    frame: test45
    object: cup
    instruction: "Put the cup behind the can and to the left of the tin."
    plans: [{anchor: 3, relation: behind}, {anchor: 7, relation: left}]
  - id: test45-05
    frame: test45
    object: ycb/teacup
    instruction: "Put the teacup behind the can, to the left of the tin and the left canister."
    plans: [{anchor: 3, relation: behind}, {anchor: 7, relation: left}, {anchor: 6, relation: left}]
  # test46: 2 tin, 3 can, 7 cereal box
  - id: test46-01
    frame: test46
    object: ycb/plate_circle
    instruction: "Put the plate behind the tin, a little to the right."
    plans: [{anchor: 2, relation: right-behind}]
  - id: test46-02
    frame: test46
    object: ycb/mug
    instruction: "Set the mug behind and to the left of the can."
    plans: [{anchor: 3, relation: left-behind}]
  - id: test46-03
    frame: test46
    object: candle
    instruction: "Put the candle behind the cereal box, on its right."
    plans: [{anchor: 7, relation: right-behind}]
  - id: test46-04
    frame: test46
    object: book
    instruction: "Lay the book behind the tin and the cereal box."
    plans: [{anchor: 2, relation: behind}, {anchor: 7, relation: behind}]
  # test47: 2 canister, 3 cereal box, 4 tin
  - id: test47-01
    frame: test47
    object: ycb/knife
    instruction: "Put the knife to the right of the canister."
    plans: [{anchor: 2, relation: right}]
  - id: test47-02
    frame: test47
    object: ycb/dish_soup
    instruction: "Please put the soup dish behind the tin."
    plans: [{anchor: 4, relation: behind}]
  - id: test47-03
    frame: test47
    object: jar
    instruction: "Put the jar behind the tin, towards the left."
    plans: [{anchor: 4, relation: left-behind}]
  - id: test47-04
    frame: test47
    object: ycb/pear
    instruction: "Put the pear behind the canister and to the right of the flat cereal box."
    plans: [{anchor: 2, relation: behind}, {anchor: 3, relation: right}]
  # test48: 2 tin, 5 can
  - id: test48-01
    frame: test48
    object: bowl
    instruction: "Place the bowl to the left of the tin."
    plans: [{anchor: 2, relation: left}]
  - id: test48-02
    frame: test48
    object: phone
    instruction: "Set the phone down in front of the can."
    plans: [{anchor: 5, relation: front}]
  - id: test48-03
    frame: test48
    object: ycb/orange
    instruction: "Put the orange in front of the can and to the left of the tin."
    plans: [{anchor: 5, relation: front}, {anchor: 2, relation: left}]
  - id: test48-04
    frame: test48
    object: bottle
    instruction: "Leave the bottle in front of the can, to its left."
    plans: [{anchor: 5, relation: left-front}]
  - id: test48-05
    frame: test48
    object: remote
    instruction: "Put the remote to the right of the can."
    plans: [{anchor: 5, relation: right}]
  # test49: 3 can, 5 cereal box, 7 tin
  - id: test49-01
    frame: test49
    object: ycb/teacup
    instruction: "Put the teacup in front of the can."
    plans: [{anchor: 3, relation: front}]
  - id: test49-02
    frame: test49
    object: mug
    instruction: "Place the mug in front of the cereal box, on the right."
    plans: [{anchor: 5, relation: right-front}]
  - id: test49-03
    frame: test49
    object: ycb/orange
    instruction: "Drop the orange to the right of the tin."
    plans: [{anchor: 7, relation: right}]
  - id: test49-04
    frame: test49
    object: can
    instruction: "Put the can to the right of the tin and behind the cereal box."
    plans: [{anchor: 7, relation: right}, {anchor: 5, relation: behind}]
  - id: test49-05
    frame: test49
    object: ycb/spoon
    instruction: "Lay the spoon behind the can and to the left of the tin."
    plans: [{anchor: 3, relation: behind}, {anchor: 7, relation: left}]
  # test50: 2 book, 4 canister, 6 cereal box, 8 can
  - id: test50-01
    frame: test50
    object: bottle
    instruction: "Stand the bottle in front of the left cereal box."
    plans: [{anchor: 6, relation: front}]
  - id: test50-02
    frame: test50
    object: ycb/pear
    instruction: "Put the pear behind and to the right of the canister."
    plans: [{anchor: 4, relation: right-behind}]
  - id: test50-03
    frame: test50
    object: glass
    instruction: "Put the glass to the left of the book and in front of the can."
    plans: [{anchor: 2, relation: left}, {anchor: 8, relation: front}]
  - id: test50-04
    frame: test50
    object: cup
    instruction: "Put the cup behind the book and the canister, to the right of the can."
    plans: [{anchor: 2, relation: behind}, {anchor: 4, relation: behind}, {anchor: 8, relation: right}]
  # test51: 2 tin, 5 canister, 8 can
  - id: test51-01
    frame: test51
    object: ycb/mug
    instruction: "Put the mug behind the canister."
    plans: [{anchor: 5, relation: behind}]
  - id: test51-02
    frame: test51
    object: ycb/fork
    instruction: "Put the fork to the left of the tin."
    plans: [{anchor: 2, relation: left}]
  - id: test51-03
    frame: test51
    object: mug
    instruction: "Put the mug to the left of the tin and in front of the canister."
    plans: [{anchor: 2, relation: left}, {anchor: 5, relation: front}]
  - id: test51-04
    frame: test51
    object: cup
    instruction: "Put the cup to the left of the tin and the can, behind the canister."
    plans: [{anchor: 2, relation: left}, {anchor: 8, relation: left}, {anchor: 5, relation: behind}]
  # test52: 2 tin, 5 book, 7 can
  - id: test52-01
    frame: test52
    object: ycb/plate_circle
    instruction: "Put the plate behind the can, on its left."
    plans: [{anchor: 7, relation: left-behind}]
  - id: test52-02
    frame: test52
    object: glass
    instruction: "Place the glass behind the book."
    plans: [{anchor: 5, relation: behind}]
  - id: test52-03
    frame: test52
    object: ycb/bowl
    instruction: "I'd like the bowl to the left of the tin and the can."
    plans: [{anchor: 2, relation: left}, {anchor: 7, relation: left}]
  - id: test52-04
    frame: test52
    object: phone
    instruction: "Put the phone in front of the can and to its left."
    plans: [{anchor: 7, relation: left-front}]
  # test53: 5 milk carton, 6 can
  - id: test53-01
    frame: test53
    object: ycb/mug
    instruction: "Move the mug behind the milk carton."
    plans: [{anchor: 5, relation: behind}]
  - id: test53-02
    frame: test53
    object: bottle
    instruction: "Put the bottle behind the can, to the left."
    plans: [{anchor: 6, relation: left-behind}]
  - id: test53-03
    frame: test53
    object: cup
    instruction: "Put the cup behind the milk carton and to the left of the can."
    plans: [{anchor: 5, relation: behind}, {anchor: 6, relation: left}]
  # test54: 4 book, 5 box, 8 mug
  - id: test54-01
    frame: test54
    object: ycb/teacup
    instruction: "Put the teacup to the right of the book."
    plans: [{anchor: 4, relation: right}]
  - id: test54-02
    frame: test54
    object: orange
    instruction: "Put the orange on top of the back box."
    plans: [{anchor: 5, relation: on}]
  - id: test54-03
    frame: test54
    object: candle
    instruction: "Put the candle in front of the book, to its left."
    plans: [{anchor: 4, relation: left-front}]
  - id: test54-04
    frame: test54
    object: glass
    instruction: "Put the glass to the left of the book and in front of the mug."
    plans: [{anchor: 4, relation: left}, {anchor: 8, relation: front}]
  - id: test54-05
    frame: test54
    object: ycb/pear
    instruction: "Put the pear in front of the back box, to its right."
    plans: [{anchor: 5, relation: right-front}]
  # test55: 2 tin, 12 milk carton, 14 bowl, 15 bowl
  - id: test55-01
    frame: test55
    object: mug
    instruction: "Put the mug between the two bowls."
    plans: [{anchor: 14, relation: left}, {anchor: 15, relation: right}]
  - id: test55-02
    frame: test55
    object: ycb/orange
    instruction: "Put the orange on top of the cookie tin."
    plans: [{anchor: 2, relation: on}]
  - id: test55-03
    frame: test55
    object: "tissue box"
    instruction: "Place the tissue box to the right of the milk carton."
    plans: [{anchor: 12, relation: right}]
  - id: test55-04
    frame: test55
    object: ycb/mug
    instruction: "Could you set the mug in front of the far bowl, to its right?"
    plans: [{anchor: 14, relation: right-front}]
  - id: test55-05
    frame: test55
    object: can
    instruction: "Put the can between the milk carton and the far bowl."
    plans: [{anchor: 12, relation: behind}, {anchor: 14, relation: front}]
  # test57: 8 dvd box, 11 tin, 13 milk carton, 14 cereal box, 17 canister
  - id: test57-01
    frame: test57
    object: mug
    instruction: "Put the mug between the tin and the back cereal box."
    plans: [{anchor: 11, relation: right-front}, {anchor: 14, relation: left-behind}]
  - id: test57-02
    frame: test57
    object: ycb/pear
    instruction: "Place the pear to the right of the tin."
    plans: [{anchor: 11, relation: right}]
  - id: test57-03
    frame: test57
    object: "glasses case"
    instruction: "Put the glasses case in front of the tin."
    plans: [{anchor: 11, relation: front}]
  - id: test57-04
    frame: test57
    object: ycb/bowl
    instruction: "Leave the bowl behind and to the left of the dvd box."
    plans: [{anchor: 8, relation: left-behind}]
  - id: test57-05
    frame: test57
    object: can
    instruction: "The can goes to the right of the milk carton and behind the canister."
    plans: [{anchor: 13, relation: right}, {anchor: 17, relation: behind}]
  # test59: 2 book, 4 bowl, 5 tin
  - id: test59-01
    frame: test59
    object: ycb/mug
    instruction: "Please put the mug in front of the tin."
    plans: [{anchor: 5, relation: front}]
  - id: test59-02
    frame: test59
    object: phone
    instruction: "Put the phone on the left book."
    plans: [{anchor: 2, relation: on}]
  - id: test59-03
    frame: test59
    object: bottle
    instruction: "Place the bottle behind the left bowl, on its right."
    plans: [{anchor: 4, relation: right-behind}]
  - id: test59-04
    frame: test59
    object: ycb/orange
    instruction: "Put the orange in front of the tin, to its right."
    plans: [{anchor: 5, relation: right-front}]
  # test60: 4 dvd box, 10 cereal box, 12 milk carton, 14 box, 16 tin
  - id: test60-01
    frame: test60
    object: ycb/teacup
    instruction: "Leave the teacup to the right of the tin."
    plans: [{anchor: 16, relation: right}]
  - id: test60-02
    frame: test60
    object: mug
    instruction: "Place the mug behind and to the right of the milk carton."
    plans: [{anchor: 12, relation: right-behind}]
  - id: test60-03
    frame: test60
    object: ycb/pear
    instruction: "Put the pear on the right cereal box."
    plans: [{anchor: 10, relation: on}]
  - id: test60-04
    frame: test60
    object: ycb/pear
    instruction: "Put the pear to the left of the dvd box."
    plans: [{anchor: 4, relation: left}]
  - id: test60-05
    frame: test60
    object: "plant pot"
    instruction: "Put the plant pot to the right of the back box."
    plans: [{anchor: 14, relation: right}]
  # test61: 3 book, 11 tin, 14 box
  - id: test61-01
    frame: test61
    object: ycb/mug
    instruction: "Move the mug to the right of the tin."
    plans: [{anchor: 11, relation: right}]
  - id: test61-02
    frame: test61
    object: phone
    instruction: "Put the phone on the left book."
    plans: [{anchor: 3, relation: on}]
  - id: test61-03
    frame: test61
    object: ycb/bowl
    instruction: "Put the bowl behind the back box, on its right."
    plans: [{anchor: 14, relation: right-behind}]
  - id: test61-04
    frame: test61
    object: ycb/orange
    instruction: "Put the orange in front of the tin, to its right."
    plans: [{anchor: 11, relation: right-front}]
  # test62: 10 can, 12 milk carton, 15 bowl
  - id: test62-01
    frame: test62
    object: ycb/pear
    instruction: "Place the pear behind the bowl, towards the left."
    plans: [{anchor: 15, relation: left-behind}]
  - id: test62-02
    frame: test62
    object: "wine glass"
    instruction: "Put the wine glass behind the back milk carton."
    plans: [{anchor: 12, relation: behind}]
  - id: test62-03
    frame: test62
    object: ycb/orange
    instruction: "Set the orange behind the can, on its left."
    plans: [{anchor: 10, relation: left-behind}]
  # test63: 6 bottle, 8 mug
  - id: test63-01
    frame: test63
    object: glass
    instruction: "Put the glass in front of the mug, to its left."
    plans: [{anchor: 8, relation: left-front}]
  - id: test63-02
    frame: test63
    object: ycb/orange
    instruction: "Put the orange to the left of the mug and behind the bottle."
    plans: [{anchor: 8, relation: left}, {anchor: 6, relation: behind}]
  - id: test63-03
    frame: test63
    object: can
    instruction: "Stand the can to the left of the bottle and the mug."
    plans: [{anchor: 6, relation: left}, {anchor: 8, relation: left}]
  # test64: 5 bowl, 12 box, 15 bottle
  - id: test64-01
    frame: test64
    object: ycb/orange
    instruction: "Put the orange on top of the back box."
    plans: [{anchor: 12, relation: on}]
  - id: test64-02
    frame: test64
    object: ycb/bowl
    instruction: "Place the bowl to the right of the back box."
    plans: [{anchor: 12, relation: right}]
  - id: test64-03
    frame: test64
    object: pen
    instruction: "Put the pen behind the back box, on the left."
    plans: [{anchor: 12, relation: left-behind}]
  - id: test64-04
    frame: test64
    object: cup
    instruction: "Put the cup behind the bowl and to the left of the bottle."
    plans: [{anchor: 5, relation: behind}, {anchor: 15, relation: left}]
  - id: test64-05
    frame: test64
    object: phone
    instruction: "Put the phone in front of the back box, on its right."
    plans: [{anchor: 12, relation: right-front}]
