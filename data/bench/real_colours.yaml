# Colour of every labelled object instance in the 19 real mOSD frames (Real split).
# Frames and classes: ../shared/data/real/mosd/{testNN.pcd, objects.yaml}, outside
# this repository. Instance id = PCD label / 10, as in objects.yaml and real.yaml.
#
# How it was made: a person looked at each frame's RGB image with every instance's
# outline and id drawn at its centroid, plus enlarged crops of each instance with
# its mask shown, and named the colours by eye (2026-12-22). Names are a person's
# judgement; a rough pixel hue count was only glanced at for a few yellow-vs-orange
# borderline cases.
#
# Palette: the project's colour names, in this fixed order (below). Each instance
# has the list of names a person would accept for it ("the red box"), main colour
# first, then ordered by how much of the visible surface has it. A plain object
# has one name; a printed box may have 2 (rarely 3) where no single colour
# dominates. The object's own colour is named, not shadows or highlights.
# Conventions: cardboard and wood = brown; silver metal = grey; transparent
# objects = the colour seen through them (cookie tins show brown cookies) or grey
# (empty CD cases); a cream / pale-yellow plastic bowl = [yellow, white].
# A comment line after a frame notes instances that were doubtful.
#
# Evaluation data only: nothing may be tuned, fitted or trained on it (same rule
# as the frames themselves, see ../shared/data/README.md).
gopla_colour_annotations: 1
palette: [red, orange, yellow, green, blue, purple, pink, brown, black, white, grey]
frames:
  test44: {2: [brown], 3: [yellow, red], 4: [yellow, orange], 5: [blue, white], 6: [white]}
  # 4: cream-yellow front with an orange photo on its lower half, white top.
  test45: {2: [yellow, white], 3: [red, blue], 4: [white], 5: [red, white], 6: [white], 7: [brown], 8: [white, orange, red]}
  # 3: clear tube of peanuts with a red lid and a blue label. 6: white with a multicolour print.
  # 8: white / golden / red pack; the golden end could as well be called yellow.
  test46: {2: [brown], 3: [red, blue], 5: [yellow, white], 6: [orange, white, red], 7: [yellow, red], 8: [blue, white]}
  # 7: label 70 also covers the white canister lying in front of the box (x 280-365,
  # y 365-425 px); the colours are those of the cereal box.
  test47: {2: [white], 3: [yellow, red], 4: [brown], 5: [yellow, orange], 6: [blue, white], 7: [orange, red, white]}
  test48: {2: [brown], 3: [yellow, white], 4: [yellow, red], 5: [blue, red], 6: [white], 7: [red, white, orange], 8: [white, yellow]}
  # 8: white box with a busy multicolour print; the second name is doubtful.
  test49: {2: [white], 3: [red, blue], 4: [white], 5: [yellow], 6: [black, brown], 7: [brown], 8: [white, blue]}
  # 6: black lid over a dark brown / beige patterned side. 8: cream-white with blue print, doubtful.
  test50: {2: [blue], 3: [red, white, orange], 4: [white], 5: [grey], 6: [yellow], 7: [white, orange], 8: [yellow, orange]}
  # 8: golden tube, between yellow and orange.
  test51: {2: [brown], 3: [blue], 4: [white, orange, red], 5: [white], 6: [yellow], 7: [orange, white], 8: [yellow, orange]}
  test52: {2: [brown], 3: [white], 4: [orange, white, red], 5: [blue], 6: [yellow], 7: [yellow, orange], 8: [orange, white]}
  test53: {2: [white], 3: [white], 4: [orange, brown], 5: [yellow, green], 6: [yellow, orange], 7: [yellow], 8: [yellow, white]}
  # 4: orange-brown (toffee) box. 8: cream bowl.
  test54: {2: [red, white, orange], 3: [brown, black], 4: [blue], 5: [yellow], 6: [white], 7: [orange, white], 8: [white]}
  # 3: beige / dark brown patterned tin, black lid mostly hidden by canister 6.
  test55: {2: [brown], 3: [green], 4: [red, white, orange], 5: [blue], 6: [white], 7: [blue, white], 8: [white, grey], 9: [orange, white], 10: [yellow, green], 11: [yellow], 12: [yellow, green], 13: [red, white], 14: [yellow, white], 15: [white]}
  # 8: clear CD case with a white paper insert. 10: olive yellow-green box.
  test57: {2: [blue], 3: [blue, green], 4: [green], 5: [red, white], 6: [blue], 7: [grey], 8: [blue, white], 9: [yellow, white], 10: [white], 11: [brown], 12: [yellow], 13: [yellow, green], 14: [orange, white], 15: [yellow, green], 16: [orange], 17: [white]}
  # 3: only a dark strip visible, dark blue with a pale green band. 7: clear CD case
  # (reflections). 15: only a sliver of an olive-yellow box visible beside box 5.
  test59: {2: [blue, purple], 3: [blue, white], 4: [white], 5: [brown], 6: [yellow], 7: [orange, yellow], 8: [red, white], 9: [yellow, white], 10: [grey, blue, red], 11: [blue], 12: [blue], 13: [yellow, green], 14: [yellow, green], 15: [white, blue], 16: [red, yellow], 17: [green, black]}
  # 2: violet-blue cover. 15: white with a multicolour print, doubtful.
  # 17: two dark green slivers either side of box 16.
  test60: {2: [grey], 3: [blue], 4: [blue, white], 5: [white], 6: [orange], 7: [blue], 8: [blue], 9: [green], 10: [yellow, red], 11: [yellow], 12: [yellow, green], 13: [yellow, white], 14: [yellow, green], 15: [white], 16: [brown]}
  # 2: clear CD case, dark things seen through it. 5: white with a multicolour print.
  test61: {2: [blue, white], 3: [blue], 4: [grey], 5: [blue], 6: [blue, white], 7: [green], 8: [white, blue], 9: [white], 10: [yellow, white], 11: [brown], 12: [white, orange], 13: [white, red, orange], 14: [yellow, green], 15: [yellow, green], 16: [yellow], 17: [red, white]}
  # 2: only a pale blue sliver at the image edge. 6: only a thin L visible (blue edge,
  # white top strip). 12: label covers a white tray and part of an orange pack.
  test62: {2: [yellow], 3: [white], 4: [orange, brown], 5: [white], 6: [brown, white], 7: [yellow], 8: [white, yellow], 9: [red, white], 10: [white], 11: [red, orange], 12: [white], 13: [green], 14: [blue], 15: [brown]}
  # 11: lying can seen in two parts either side of canister 10: red label at one end,
  # tan-orange at the other; doubtful.
  test63: {2: [red, white], 3: [brown, white], 4: [white], 5: [orange], 6: [yellow], 7: [blue], 8: [white], 9: [orange, brown], 10: [green], 11: [white], 12: [white], 13: [brown], 14: [white], 15: [yellow], 16: [grey]}
  # 10: NOT one object. Raw label 101 (125k points) is the background around the table
  # (walls, floor, far table edge), 102 is part of the dark green book between 9 and 12,
  # 100 a small patch near box 16. [green] names that book, the only object in it.
  test64: {2: [white, blue], 3: [white], 4: [grey], 5: [brown], 6: [blue, white], 7: [green], 8: [brown, white], 9: [yellow, white], 10: [orange], 11: [white], 12: [orange, white], 13: [orange, yellow], 14: [white], 15: [yellow], 16: [red, white]}
  # 13: only small pieces visible behind book 7, doubtful.
