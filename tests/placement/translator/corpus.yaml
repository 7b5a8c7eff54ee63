# Instructions for the rule_based translator with the plans they must give.
# Scenes are detections in the support frame (x to the viewer's right, y away
# from the viewer, metres); `support` is the support's extent. Per case:
# scene, object (request.object), instruction, and either `expect` (a list of
# [anchor id, relation], order-insensitive) or `error` (anchor_not_found for
# InfeasibleError, input for InputError). Free-side answers ("next to") follow
# from the geometry: docs/plugins/translators.md explains the rule.
scenes:
  office:
    support: {min: [-0.7, -0.4], max: [0.7, 0.4]}
    objects:
      - {id: 1, class: keyboard, colour: black, center: [0.0, -0.15, 0.015], size: [0.44, 0.14, 0.03]}
      - {id: 2, class: monitor, colour: black, center: [0.0, 0.25, 0.2], size: [0.55, 0.18, 0.4]}
      - {id: 3, class: mouse, colour: gray, center: [0.32, -0.15, 0.02], size: [0.06, 0.11, 0.04]}
      - {id: 4, class: mug, colour: blue, center: [-0.4, -0.1, 0.05], size: [0.1, 0.1, 0.1]}
      - {id: 5, class: mug, colour: red, center: [0.5, 0.1, 0.05], size: [0.1, 0.1, 0.1]}
      - {id: 6, class: mug, colour: white, center: [0.45, -0.3, 0.05], size: [0.1, 0.1, 0.1]}
      - {id: 7, class: book, colour: brown, center: [-0.45, 0.22, 0.02], size: [0.16, 0.24, 0.04]}
      - {id: 8, class: book, colour: green, center: [-0.61, -0.05, 0.02], size: [0.16, 0.24, 0.04]}
      - {id: 9, class: bottle, colour: green, center: [0.4, 0.3, 0.11], size: [0.08, 0.08, 0.22]}
      - {id: 10, class: phone, colour: black, center: [0.15, -0.31, 0.005], size: [0.08, 0.16, 0.01]}
      - {id: 11, class: lamp, colour: white, center: [0.6, -0.05, 0.2], size: [0.15, 0.15, 0.4]}
  kitchen:
    support: {min: [-0.6, -0.4], max: [0.6, 0.4]}
    objects:
      - {id: 1, class: plate, colour: white, center: [0.0, 0.0, 0.01], size: [0.26, 0.26, 0.02]}
      - {id: 2, class: bowl, colour: blue, center: [0.0, 0.28, 0.035], size: [0.16, 0.16, 0.07]}
      - {id: 3, class: fork, colour: silver, center: [-0.2, 0.0, 0.008], size: [0.025, 0.19, 0.015]}
      - {id: 4, class: knife, colour: silver, center: [0.19, 0.0, 0.005], size: [0.02, 0.22, 0.01]}
      - {id: 5, class: spoon, colour: silver, center: [0.24, 0.0, 0.01], size: [0.04, 0.17, 0.02]}
      - {id: 6, class: spoon, colour: gold, center: [0.45, 0.1, 0.01], size: [0.04, 0.17, 0.02]}
      - {id: 7, class: glass, colour: clear, center: [0.25, 0.25, 0.06], size: [0.075, 0.075, 0.12]}
      - {id: 8, class: glass, colour: clear, center: [-0.3, 0.28, 0.06], size: [0.075, 0.075, 0.12]}
      - {id: 9, class: bottle, colour: green, center: [-0.5, 0.3, 0.125], size: [0.08, 0.08, 0.25]}
      - {id: 10, class: jar, colour: red, center: [-0.45, -0.25, 0.065], size: [0.09, 0.09, 0.13]}
      - {id: 11, class: cup, colour: yellow, center: [0.45, -0.25, 0.05], size: [0.085, 0.085, 0.095]}
      - {id: 12, class: saucer, colour: white, center: [0.25, -0.28, 0.01], size: [0.145, 0.145, 0.02]}
  study:
    support: {min: [-0.5, -0.35], max: [0.5, 0.35]}
    objects:
      - {id: 1, class: laptop, colour: gray, center: [0.0, 0.05, 0.01], size: [0.34, 0.24, 0.02]}
      - {id: 2, class: notebook, colour: red, center: [-0.32, -0.1, 0.005], size: [0.15, 0.21, 0.01]}
      - {id: 3, class: pen, colour: blue, center: [0.25, -0.15, 0.006], size: [0.012, 0.14, 0.012]}
      - {id: 4, class: pen, colour: black, center: [0.3, -0.15, 0.006], size: [0.012, 0.14, 0.012]}
      - {id: 5, class: pencil, colour: yellow, center: [0.35, -0.15, 0.004], size: [0.008, 0.17, 0.008]}
      - {id: 6, class: lamp, colour: black, center: [-0.35, 0.22, 0.2], size: [0.15, 0.15, 0.4]}
      - {id: 7, class: plant pot, colour: green, center: [0.38, 0.22, 0.075], size: [0.12, 0.12, 0.15]}
      - {id: 8, class: phone, colour: white, center: [0.12, -0.25, 0.005], size: [0.07, 0.15, 0.01]}
  shelf:
    support: {min: [-0.4, -0.2], max: [0.4, 0.2]}
    objects:
      - {id: 1, class: vase, colour: blue, center: [-0.2, 0.0, 0.1], size: [0.1, 0.1, 0.2]}
      - {id: 2, class: candle, colour: white, center: [0.1, 0.05, 0.05], size: [0.07, 0.07, 0.1]}
      - {id: 3, class: clock, colour: black, center: [0.3, -0.1, 0.06], size: [0.12, 0.06, 0.12]}

cases:
  # --- the nine relations, many phrasings (office) ---
  - {scene: office, object: pen, instruction: "Put the pen to the left of the keyboard.", expect: [[1, left]]}
  - {scene: office, object: pen, instruction: "place it on the left side of the keyboard please", expect: [[1, left]]}
  - {scene: office, object: pen, instruction: "Could you put the pen left of the monitor?", expect: [[2, left]]}
  - {scene: office, object: pen, instruction: "Put it on the right-hand side of the keyboard.", expect: [[1, right]]}
  - {scene: office, object: pen, instruction: "pen goes right of the lamp", expect: [[11, right]]}
  - {scene: office, object: pen, instruction: "Set it down in front of the monitor.", expect: [[2, front]]}
  - {scene: office, object: pen, instruction: "put it before the lamp", expect: [[11, front]]}
  - {scene: office, object: pen, instruction: "Put the pen behind the keyboard.", expect: [[1, behind]]}
  - {scene: office, object: pen, instruction: "in back of the phone, please", expect: [[10, behind]]}
  - {scene: office, object: pen, instruction: "at the back of the mouse", expect: [[3, behind]]}
  - {scene: office, object: pen, instruction: "Place it behind and to the right of the keyboard.", expect: [[1, right-behind]]}
  - {scene: office, object: pen, instruction: "to the front left of the monitor", expect: [[2, left-front]]}
  - {scene: office, object: pen, instruction: "put it in front and to the left of the lamp", expect: [[11, left-front]]}
  - {scene: office, object: pen, instruction: "Put it to the left of and behind the phone", expect: [[10, left-behind]]}
  - {scene: office, object: pen, instruction: "place the pen at the back left corner of the keyboard", expect: [[1, left-behind]]}
  - {scene: office, object: pen, instruction: "front-right of the keyboard", expect: [[1, right-front]]}
  - {scene: office, object: pen, instruction: "Put the pen on top of the green book.", expect: [[8, on]]}
  - {scene: office, object: pen, instruction: "put it on the book", expect: [[7, on]]}
  - {scene: office, object: phone, instruction: "Put the phone onto the brown book", expect: [[7, on]]}
  - {scene: office, object: pen, instruction: "Place it above the keyboard", expect: [[1, on]]}
  - {scene: office, object: pen, instruction: "Could you please put the pen to the right of the mouse? Thanks!", expect: [[3, right]]}
  - {scene: office, object: pen, instruction: "I'd like the pen in front of the keyboard", expect: [[1, front]]}
  - {scene: office, object: pen, instruction: "Leave it on the far side of the keyboard", expect: [[1, behind]]}
  - {scene: office, object: pen, instruction: "Put the pen closer to me than the keyboard", expect: [[1, front]]}
  - {scene: office, object: pen, instruction: "Put it to the keyboard's left.", expect: [[1, left]]}
  - {scene: office, object: pen, instruction: "on the monitor's right hand side", expect: [[2, right]]}
  - {scene: office, object: pen, instruction: "Put it diagonally behind and to the left of the lamp", expect: [[11, left-behind]]}
  - {scene: office, object: pen, instruction: "put it right behind the mouse", expect: [[3, behind]]}
  - {scene: office, object: pen, instruction: "just in front of the phone", expect: [[10, front]]}
  - {scene: office, object: pen, instruction: "rear right of the monitor", expect: [[2, right-behind]]}
  - {scene: office, object: pen, instruction: "Pop the pen to the left of the keyboard, ta", expect: [[1, left]]}
  - {scene: office, object: pen, instruction: "Would you mind setting it behind the monitor", expect: [[2, behind]]}
  - {scene: office, object: pen, instruction: "I want my pen in front of my keyboard", expect: [[1, front]]}
  - {scene: office, object: pen, instruction: "move the pen infront of the phone", expect: [[10, front]]}
  - {scene: office, object: pen, instruction: "to the rigth of the keyboard", expect: [[1, right]]}
  - {scene: office, object: pen, instruction: "Put the pen at the front of the bottle", expect: [[9, front]]}
  - {scene: office, object: pen, instruction: "place it to the back right of the keyboard", expect: [[1, right-behind]]}
  - {scene: office, object: pen, instruction: "on the left of the phone, please", expect: [[10, left]]}
  - {scene: office, object: pen, instruction: "could you set the pen down just left of the mouse", expect: [[3, left]]}
  - {scene: office, object: pen, instruction: "Put it ahead of the keyboard", expect: [[1, front]]}
  - {scene: office, object: pen, instruction: "put it on the other side of the monitor", expect: [[2, behind]]}
  - {scene: office, object: pen, instruction: "put it beyond the keyboard", expect: [[1, behind]]}
  - {scene: office, object: pen, instruction: "LEFT OF THE LAMP", expect: [[11, left]]}
  - {scene: office, object: pen, instruction: "the pen belongs to the right of the phone", expect: [[10, right]]}
  - {scene: office, object: pen, instruction: "Put it in front of the mouse but behind the phone", expect: [[3, front], [10, behind]]}
  - {scene: office, object: pen, instruction: "to the front right of the blue mug", expect: [[4, right-front]]}
  - {scene: office, object: pen, instruction: "Put it left-front of the lamp", expect: [[11, left-front]]}
  - {scene: office, object: pen, instruction: "put it on the rear side of the phone", expect: [[10, behind]]}

  # --- colours, ordinals, positions, synonyms (office) ---
  - {scene: office, object: pen, instruction: "Put it next to the blue mug", expect: [[4, front]]}
  - {scene: office, object: pen, instruction: "put the pen to the right of the red mug", expect: [[5, right]]}
  - {scene: office, object: pen, instruction: "left of the white mug", expect: [[6, left]]}
  - {scene: office, object: pen, instruction: "Put it behind the second mug from the left", expect: [[6, behind]]}
  - {scene: office, object: pen, instruction: "Put it in front of the leftmost mug", expect: [[4, front]]}
  - {scene: office, object: pen, instruction: "to the left of the rightmost mug", expect: [[5, left]]}
  - {scene: office, object: pen, instruction: "Put it to the right of the mug on the left", expect: [[4, right]]}
  - {scene: office, object: pen, instruction: "put it behind the nearest mug", expect: [[6, behind]]}
  - {scene: office, object: pen, instruction: "in front of the mug that is farthest from me", expect: [[5, front]]}
  - {scene: office, object: pen, instruction: "to the left of the far mug", expect: [[5, left]]}
  - {scene: office, object: pen, instruction: "Put it left of the mug", expect: [[4, left]]}
  - {scene: office, object: pen, instruction: "on the green book", expect: [[8, on]]}
  - {scene: office, object: pen, instruction: "There are two books; put the pen on the green one", expect: [[8, on]]}
  - {scene: office, object: pen, instruction: "put it in front of the third mug from the left", expect: [[5, front]]}
  - {scene: office, object: pen, instruction: "put the pen behind the first book from the right", expect: [[7, behind]]}
  - {scene: office, object: pen, instruction: "Put the pen next to the red cup", expect: [[5, left]]}
  - {scene: office, object: pen, instruction: "in front of the bottle", expect: [[9, front]]}
  - {scene: office, object: pen, instruction: "put it next to the screen", expect: [[2, right]]}
  - {scene: office, object: pen, instruction: "behind the display", expect: [[2, behind]]}
  - {scene: office, object: pen, instruction: "to the left of the computer mouse", expect: [[3, left]]}
  - {scene: office, object: pen, instruction: "in front of the smartphone", expect: [[10, front]]}
  - {scene: office, object: pen, instruction: "put it left of the desk lamp", expect: [[11, left]]}
  - {scene: office, object: phone, instruction: "Place the phone on top of the second book from the right", expect: [[8, on]]}
  - {scene: office, object: pen, instruction: "to the right of the mug closest to the keyboard", expect: [[4, right]]}
  - {scene: office, object: pen, instruction: "behind the mug next to the lamp", expect: [[5, behind]]}
  - {scene: office, object: pen, instruction: "left of the second mug counting from the right", expect: [[6, left]]}
  - {scene: office, object: pen, instruction: "put the pen in front of the last mug", expect: [[5, front]]}
  - {scene: office, object: pen, instruction: "to the right of the green bottle", expect: [[9, right]]}
  - {scene: office, object: pen, instruction: "on the book to the left", expect: [[8, on]]}
  - {scene: office, object: pen, instruction: "in front of the mug in the middle", expect: [[6, front]]}
  - {scene: office, object: pen, instruction: "put it behind the mug closest to me", expect: [[6, behind]]}
  - {scene: office, object: pen, instruction: "to the left of the cup", expect: [[4, left]]}

  # --- next to: the side with the most room (office) ---
  - {scene: office, object: pen, instruction: "next to the lamp", expect: [[11, left]]}
  - {scene: office, object: pen, instruction: "beside the keyboard", expect: [[1, behind]]}
  - {scene: office, object: pen, instruction: "near the monitor", expect: [[2, right]]}
  - {scene: office, object: pen, instruction: "Put it by the red mug", expect: [[5, left]]}
  - {scene: office, object: pen, instruction: "close to the blue mug please", expect: [[4, front]]}
  - {scene: office, object: pen, instruction: "next to the lamp, on its right", expect: [[11, right]]}
  - {scene: office, object: pen, instruction: "Put it next to the keyboard, on the left", expect: [[1, left]]}
  - {scene: office, object: pen, instruction: "Put the pen next to the mug on the right", expect: [[5, left]]}
  - {scene: office, object: pen, instruction: "next to the monitor, in front", expect: [[2, front]]}
  - {scene: office, object: pen, instruction: "Put it besides the lamp", expect: [[11, left]]}
  - {scene: office, object: pen, instruction: "Please put the pen on the table next to the keyboard", expect: [[1, behind]]}
  - {scene: office, object: pen, instruction: "somewhere near the red mug would be great", expect: [[5, left]]}
  - {scene: office, object: pen, instruction: "alongside the monitor", expect: [[2, right]]}
  - {scene: office, object: pen, instruction: "put it right next to the lamp", expect: [[11, left]]}

  # --- between ---
  - {scene: office, object: pen, instruction: "Put it between the keyboard and the lamp", expect: [[1, right], [11, left]]}
  - {scene: office, object: pen, instruction: "in between the blue mug and the keyboard", expect: [[4, right], [1, left]]}
  - {scene: office, object: pen, instruction: "between the monitor and the bottle please", expect: [[2, right], [9, left]]}
  - {scene: office, object: pen, instruction: "Place it between the two books", expect: [[7, left-front], [8, right-behind]]}
  - {scene: office, object: pen, instruction: "halfway between the mouse and the red mug", expect: [[3, right-behind], [5, left-front]]}
  - {scene: kitchen, object: spoon, instruction: "between the plate and the bowl", expect: [[1, behind], [2, front]]}
  - {scene: kitchen, object: spoon, instruction: "put the spoon between the two glasses", expect: [[7, left], [8, right]]}
  - {scene: study, object: pen, instruction: "between the lamp and the plant pot", expect: [[6, right], [7, left]]}
  - {scene: study, object: pen, instruction: "put it in between the laptop and the notebook", expect: [[1, left-front], [2, right-behind]]}

  # --- handedness ---
  - {scene: office, object: pen, instruction: "I am left-handed, help me place the pen", expect: [[1, left]]}
  - {scene: office, object: pen, instruction: "I'm right handed. Where should the pen go?", expect: [[1, right]]}
  - {scene: office, object: pen, instruction: "Put the pen where a lefty can reach it", expect: [[1, left]]}
  - {scene: office, object: pen, instruction: "I write with my left hand", expect: [[1, left]]}
  - {scene: office, object: pen, instruction: "for a right-handed person", expect: [[1, right]]}
  - {scene: office, object: mouse, instruction: "I am left handed, put the mouse next to the keyboard", expect: [[1, left]]}
  - {scene: office, object: pen, instruction: "I'm left-handed but put it to the right of the monitor", expect: [[2, right]]}
  - {scene: office, object: pen, instruction: "place it on my left", expect: [[1, left]]}
  - {scene: office, object: pen, instruction: "Put it on my right side", expect: [[1, right]]}
  - {scene: study, object: pen, instruction: "I am left-handed", expect: [[1, left]]}
  - {scene: study, object: pen, instruction: "right-handed user here, place the pen", expect: [[1, right]]}
  - {scene: shelf, object: pen, instruction: "I'm left handed", expect: [[2, left]]}
  - {scene: kitchen, object: fork, instruction: "I'm left-handed, place the fork", expect: [[1, left]]}
  - {scene: office, object: pen, instruction: "As a southpaw I need the pen handy", expect: [[1, left]]}

  # --- groups ---
  - {scene: office, object: mug, instruction: "put it with the others", expect: [[5, left]]}
  - {scene: office, object: mug, instruction: "Put the mug with the other mugs", expect: [[5, left]]}
  - {scene: office, object: mug, instruction: "where the mugs are", expect: [[5, left]]}
  - {scene: office, object: models/mug/mug_02.obj, instruction: "put it together with the rest", expect: [[5, left]]}
  - {scene: office, object: pen, instruction: "put it with the others", error: anchor_not_found}
  - {scene: office, object: pen, instruction: "put it next to the mugs", expect: [[5, left]]}
  - {scene: office, object: pen, instruction: "to the left of the mugs", expect: [[4, left]]}
  - {scene: office, object: pen, instruction: "in front of the books", expect: [[8, front]]}

  # --- several clauses ---
  - {scene: office, object: pen, instruction: "left of the blue mug and in front of the keyboard", expect: [[4, left], [1, front]]}
  - {scene: office, object: pen, instruction: "Put it behind the phone and to the right of the keyboard", expect: [[10, behind], [1, right]]}
  - {scene: office, object: pen, instruction: "to the left of the lamp and the red mug", expect: [[11, left], [5, left]]}
  - {scene: office, object: pen, instruction: "in front of the monitor, and to the left of the mouse", expect: [[2, front], [3, left]]}
  - {scene: office, object: pen, instruction: "put it on the right of the keyboard and behind the white mug", expect: [[1, right], [6, behind]]}
  # Two relations sharing one anchor ("X of and Y of the Z").
  - {scene: office, object: pen, instruction: "put it behind and to the right of the phone", expect: [[10, right-behind]]}
  - {scene: office, object: pen, instruction: "left of and behind the blue mug", expect: [[4, left-behind]]}
  - {scene: kitchen, object: spoon, instruction: "to the right of and in front of the bottle", expect: [[9, right-front]]}

  # --- errors ---
  - {scene: office, object: pen, instruction: "Put it next to the teapot", error: anchor_not_found}
  - {scene: office, object: pen, instruction: "", error: input}
  - {scene: office, object: pen, instruction: "  ... ", error: input}
  - {scene: office, object: pen, instruction: "hello there", error: input}
  - {scene: office, object: pen, instruction: "put the pen down", error: input}
  - {scene: office, object: pen, instruction: "left of the sofa", error: anchor_not_found}
  # two references that find the scene's only bottle: the scene's fault; the same words twice: the instruction's
  - {scene: office, object: pen, instruction: "put the pen between the leftmost bottle and the rightmost bottle", error: anchor_not_found}
  - {scene: office, object: pen, instruction: "put the pen between the lamp and the lamp", error: input}
  - {scene: office, object: pen, instruction: "put it to the left", error: input}
  - {scene: office, object: pen, instruction: "on the desk", error: input}
  - {scene: office, object: pen, instruction: "next to the purple mug", error: anchor_not_found}
  - {scene: office, object: pen, instruction: "behind the fourth mug from the left", error: anchor_not_found}
  - {scene: office, object: pen, instruction: "under the lamp", error: input}
  - {scene: office, object: pen, instruction: "between the keyboard and the teapot", error: anchor_not_found}
  - {scene: office, object: pen, instruction: "behind the third book", error: anchor_not_found}
  - {scene: shelf, object: pen, instruction: "between the vases", error: anchor_not_found}
  - {scene: office, object: pen, instruction: "put it somewhere nice", error: input}
  # Issue 21, B9: contradictory relations to one anchor are refused, not half-read.
  - {scene: office, object: pen, instruction: "put the pen left of and right of the keyboard", error: input}
  - {scene: office, object: pen, instruction: "left of the keyboard and right of the keyboard", error: input}
  - {scene: office, object: pen, instruction: "in front of and behind the monitor", error: input}
  - {scene: office, object: pen, instruction: "on and left of the brown book", error: input}
  - {scene: office, object: pen, instruction: "behind the lamp and in front of the lamp", error: input}

  # --- kitchen ---
  - {scene: kitchen, object: fork, instruction: "Put the fork to the left of the plate", expect: [[1, left]]}
  - {scene: kitchen, object: glass, instruction: "put the glass behind the plate", expect: [[1, behind]]}
  - {scene: kitchen, object: cup, instruction: "place the cup on the saucer", expect: [[12, on]]}
  - {scene: kitchen, object: spoon, instruction: "put it in the bowl", expect: [[2, on]]}
  - {scene: kitchen, object: glass, instruction: "to the right of the wine glass", expect: [[7, right]]}
  - {scene: kitchen, object: spoon, instruction: "behind the left glass", expect: [[8, behind]]}
  - {scene: kitchen, object: spoon, instruction: "in front of the bottle", expect: [[9, front]]}
  - {scene: kitchen, object: spoon, instruction: "left of the red jar", expect: [[10, left]]}
  - {scene: kitchen, object: spoon, instruction: "put it to the right of the yellow cup", expect: [[11, right]]}
  - {scene: kitchen, object: knife, instruction: "on the plate", expect: [[1, on]]}
  - {scene: kitchen, object: knife, instruction: "put the knife on the right side of the plate", expect: [[1, right]]}
  - {scene: kitchen, object: bowl, instruction: "Put the bowl behind the plate and left of the glass", expect: [[1, behind], [7, left]]}
  - {scene: kitchen, object: knife, instruction: "the knife goes right of the fork", expect: [[3, right]]}
  - {scene: kitchen, object: fork, instruction: "put the fork left of the knife", expect: [[4, left]]}
  - {scene: kitchen, object: saucer, instruction: "Put the saucer in front of the cup", expect: [[11, front]]}
  - {scene: kitchen, object: glass, instruction: "put it behind the goblet", expect: [[11, behind]]}
  - {scene: kitchen, object: glass, instruction: "to the left of the tumbler", expect: [[7, left]]}
  - {scene: kitchen, object: fork, instruction: "in front of the dish", expect: [[1, front]]}
  - {scene: kitchen, object: spoon, instruction: "on top of the white saucer", expect: [[12, on]]}
  - {scene: kitchen, object: spoon, instruction: "behind the gold spoon", expect: [[6, behind]]}
  - {scene: kitchen, object: spoon, instruction: "put the spoon on the right of the silver spoon", expect: [[5, right]]}

  # --- study ---
  - {scene: study, object: phone, instruction: "put the phone to the right of the laptop", expect: [[1, right]]}
  - {scene: study, object: pen, instruction: "in front of the notebook", expect: [[2, front]]}
  - {scene: study, object: pen, instruction: "on the notebook", expect: [[2, on]]}
  - {scene: study, object: pen, instruction: "behind the black pen", expect: [[4, behind]]}
  - {scene: study, object: pen, instruction: "left of the blue pen", expect: [[3, left]]}
  - {scene: study, object: pen, instruction: "to the right of the pencil", expect: [[5, right]]}
  - {scene: study, object: pen, instruction: "on top of the laptop", expect: [[1, on]]}
  - {scene: study, object: pen, instruction: "put it in front of the notebook computer", expect: [[1, front]]}
  - {scene: study, object: pencil, instruction: "put it left of the pens", expect: [[3, left]]}
  - {scene: study, object: pencil, instruction: "to the right of the pens", expect: [[4, right]]}
  - {scene: study, object: pen, instruction: "Can you help me with the pen? Put it left of the laptop", expect: [[1, left]]}
  - {scene: study, object: pen, instruction: "the pen should be on the left hand side of the laptop", expect: [[1, left]]}
  - {scene: study, object: pen, instruction: "Put it to the right of the laptop, a bit in front", expect: [[1, right-front]]}
  - {scene: study, object: pen, instruction: "behind the notepad", expect: [[2, behind]]}
  - {scene: study, object: pen, instruction: "left of the flowerpot", expect: [[7, left]]}
  - {scene: study, object: pen, instruction: "place it in front of the lamp on the left", expect: [[6, front]]}

  # --- next to in the kitchen and the study (free room from the footprints) ---
  - {scene: kitchen, object: spoon, instruction: "next to the mug", expect: [[10, right]]}  # no mug: the most similar present category, the jar
  - {scene: kitchen, object: spoon, instruction: "next to the cup", expect: [[11, behind]]}
  - {scene: kitchen, object: glass, instruction: "place it by the jar", expect: [[10, right]]}
  - {scene: kitchen, object: fork, instruction: "put it next to the dish", expect: [[1, front]]}
  - {scene: kitchen, object: spoon, instruction: "Put it with the other spoons", expect: [[6, front]]}
  - {scene: kitchen, object: spoon, instruction: "where the spoons are", expect: [[6, front]]}
  - {scene: kitchen, object: spoon, instruction: "among the spoons", expect: [[6, front]]}
  - {scene: kitchen, object: cup, instruction: "beside the bowl", expect: [[2, left]]}
  - {scene: study, object: pen, instruction: "put it with the others", expect: [[3, left]]}
  - {scene: study, object: pencil, instruction: "put it with the pens", expect: [[3, left]]}
  - {scene: study, object: pen, instruction: "stick it beside the notebook", expect: [[2, right]]}
  - {scene: study, object: pen, instruction: "next to the plant", expect: [[7, left]]}
  - {scene: study, object: pen, instruction: "put it near the lamp", expect: [[6, right]]}
  - {scene: study, object: mug, instruction: "close to the laptop", expect: [[1, right]]}
  - {scene: kitchen, object: spoon, instruction: "in front of the teapot", error: anchor_not_found}
  - {scene: office, object: pen, instruction: "Put it in front of the plate", error: anchor_not_found}

  # --- longer and looser sentences ---
  - {scene: study, object: pen, instruction: "Put the pen on the left next to the laptop", expect: [[1, left]]}
  - {scene: office, object: pen, instruction: "place the pen in my office next to the lamp", expect: [[11, left]]}
  - {scene: office, object: pen, instruction: "put the pen under the lamp and next to the red mug", expect: [[5, left]]}
  - {scene: office, object: pen, instruction: "put it to the north of the mug", error: input}
  - {scene: office, object: pen, instruction: "Hey robot, can you grab the pen and drop it off beside my keyboard?", expect: [[1, behind]]}
  - {scene: office, object: pen, instruction: "the pen needs to go in front of the mug on the far right", expect: [[5, front]]}
  - {scene: office, object: pen, instruction: "put it between the blue and the red mug", expect: [[4, right], [5, left]]}
  - {scene: office, object: pen, instruction: "place it between the mugs", expect: [[5, front], [6, behind]]}
  - {scene: office, object: pen, instruction: "Put the pen to the left of the keyboard and the mouse", expect: [[1, left], [3, left]]}
  - {scene: office, object: pen, instruction: "in front of the keyboard, slightly to the right", expect: [[1, right-front]]}
  - {scene: office, object: pen, instruction: "next to the book nearest to the monitor", expect: [[7, left]]}
  - {scene: office, object: pen, instruction: "put it on the table in front of the monitor", expect: [[2, front]]}
  - {scene: office, object: pen, instruction: "Put it on the right of the white lamp", expect: [[11, right]]}
  - {scene: office, object: pen, instruction: "put it to the left of the bottles", expect: [[9, left]]}
  - {scene: office, object: pen, instruction: "behind the books, please", expect: [[7, behind]]}
  - {scene: office, object: pen, instruction: "put it on one of the books", expect: [[7, on]]}
  - {scene: office, object: pen, instruction: "I'd love it if you could put it by the phone", expect: [[10, left]]}
  - {scene: office, object: pen, instruction: "Place the pen at the right end of the keyboard", expect: [[1, right]]}
  - {scene: office, object: pen, instruction: "left of the black phone", expect: [[10, left]]}
  - {scene: office, object: pen, instruction: "to the left of the black one", expect: [[1, left]]}
  - {scene: office, object: mug, instruction: "put the mug next to the other ones", expect: [[5, left]]}
  - {scene: office, object: pen, instruction: "Put it in the middle of the keyboard and the monitor", expect: [[1, behind], [2, front]]}
  - {scene: kitchen, object: fork, instruction: "Put the fork on the left side of the plate, like a proper table setting", expect: [[1, left]]}
  - {scene: kitchen, object: spoon, instruction: "put it to the right of the knife", expect: [[4, right]]}
  - {scene: kitchen, object: spoon, instruction: "put it in the cup", expect: [[11, on]]}
  - {scene: kitchen, object: spoon, instruction: "Put it behind the glass on the right", expect: [[7, behind]]}
  - {scene: kitchen, object: bowl, instruction: "Put the bowl to the left of the spoons", expect: [[5, left]]}
  # sequential arrangement (gopla arrange): the anchor is an object placed in an earlier step
  - {scene: kitchen, object: fork, instruction: "the fork goes left of the plate I just put down", expect: [[1, left]]}
  - {scene: kitchen, object: knife, instruction: "put the knife right of the plate I placed", expect: [[1, right]]}
  - {scene: kitchen, object: cup, instruction: "the cup goes behind and to the right of the plate I've just set down", expect: [[1, right-behind]]}
  - {scene: kitchen, object: spoon, instruction: "put it in front of the bowl that I put there a moment ago", expect: [[2, front]]}
  - {scene: study, object: pen, instruction: "I'm a lefty; the pen goes next to the notebook", expect: [[2, left]]}
  - {scene: study, object: pen, instruction: "Could you put the pen next to the laptop, on its left side?", expect: [[1, left]]}
  - {scene: study, object: pen, instruction: "place it in front of the pencil and to the left of the phone", expect: [[5, front], [8, left]]}
  - {scene: office, object: pen, instruction: "put it in front of the keyboard near the phone", expect: [[1, front], [10, left]]}
  - {scene: office, object: pen, instruction: "Put it on top of the book on the right", expect: [[7, on]]}
