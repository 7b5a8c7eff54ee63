# Setting a place at the dining table of data/demo/dinner-table.yaml, one
# object after another; each step sees the objects placed before it.
#   build/bin/gopla scene render data/demo/dinner-table.yaml --out /tmp/dinner
#   build/bin/gopla arrange --pipeline pipelines/gopla-offline.yaml --scene /tmp/dinner \
#       --plan data/demo/arrange-dinner.yaml --out /tmp/dinner-set --viz /tmp/dinner-set.png
on_infeasible: continue
steps:
  - { id: plate, object: plate, instruction: "put the plate in front of the vase" }
  - { id: fork,  object: fork,  instruction: "the fork goes left of the plate I just put down" }
  - { id: knife, object: knife, instruction: "put the knife to the right of the plate" }
  - { id: glass, object: glass, instruction: "put the glass behind and to the right of the plate" }
