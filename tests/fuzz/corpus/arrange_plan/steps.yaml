steps:
  - {id: cup, object: mug, instruction: put the mug left of the bowl}
  - {object: bowl, instruction: in front of the cup}
