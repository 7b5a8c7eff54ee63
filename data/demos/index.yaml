# The human demonstration scenes of the data generator (paper §III-C,
# docs/datagen.md): one table-top arrangement per file, in the layout format
# of gopla::geometry::read_layout (schemas/demo.schema.json). The generator
# augments the `train` demos; the `test` ones (each a different scene type)
# are held out for evaluating on arrangements it never saw.
# Checked by tests/datagen/demos (ctest -L datagen): every file here is listed
# exactly once.
gopla_demos: 1
demos:
  - { file: office-desk-right.yaml,   split: train, scene: office desk,     description: "right-handed office desk: monitor, keyboard, mouse and mug on the right, notes and lamp on the left" }
  - { file: office-desk-left.yaml,    split: test,  scene: office desk,     description: "left-handed office desk: mouse and mug on the left, notebook and lamp on the right" }
  - { file: study-desk-laptop.yaml,   split: train, scene: study desk,      description: "study desk with a laptop pushed back, notebook and pen in front, textbook on the left" }
  - { file: gaming-desk.yaml,         split: train, scene: gaming desk,     description: "gaming desk: wide monitor between speakers, keyboard shifted left for a large mouse area" }
  - { file: dining-for-one.yaml,      split: train, scene: dining table,    description: "dining table set for one: bowl on plate, fork left, knife and spoon right, glass above the knife" }
  - { file: dining-for-two.yaml,      split: test,  scene: dining table,    description: "dining table set for two facing each other, candle, salad bowl and wine in between" }
  - { file: breakfast-tray.yaml,      split: train, scene: tray,            description: "breakfast tray: plate with orange and knife, teacup on saucer, juice, jam, spoon" }
  - { file: breakfast-table.yaml,     split: train, scene: kitchen table,   description: "cereal breakfast: bowl and spoon, cereal box and milk behind, juice, fruit, toast plate" }
  - { file: coffee-station.yaml,      split: train, scene: kitchen counter, description: "coffee station on a kitchen counter: canisters along the wall, mugs, milk and a cup in front" }
  - { file: bathroom-sink-shelf.yaml, split: train, scene: bathroom shelf,  description: "narrow shelf above the sink: tooth glass, toothbrushes, soap on its dish, hand wash, cream" }
  - { file: nightstand.yaml,          split: test,  scene: nightstand,      description: "nightstand right of the bed: lamp, alarm clock, book with glasses case, phone and water" }
  - { file: coffee-table.yaml,        split: train, scene: coffee table,    description: "living-room coffee table: snack bowl, plant, candle, magazine with remote, two mugs" }
  - { file: tv-stand.yaml,            split: train, scene: sideboard,       description: "TV sideboard: speakers at both ends, DVDs and CDs upright, remote, plant, candle, clock" }
  - { file: workbench.yaml,           split: train, scene: workbench,       description: "electronics workbench: organiser and jars at the back, project box in front, notes right" }
  - { file: cafe-table.yaml,          split: train, scene: cafe table,      description: "cafe table for one: coffee on saucer with spoon, dessert plate with fork, water, sugar, vase" }
  - { file: meeting-table.yaml,       split: train, scene: meeting table,   description: "meeting table for three: speakerphone in the centre, laptops, notebook, mug, water bottles" }
  - { file: craft-desk.yaml,          split: train, scene: craft desk,      description: "watercolour craft desk: sketchbook centred, pencils, palette and brush water on the right" }
  - { file: bar-counter.yaml,         split: test,  scene: bar counter,     description: "bar counter: liquor bottles at the back, wine glasses and tumbler at the front, nuts, candle" }
