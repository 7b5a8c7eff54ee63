# The household categories gopla knows: WordNet sense (for functional
# similarity), real size ranges in metres (x = width, y = depth, z = height,
# for the object standing as usual), whether it is a plausible anchor of a
# placement instruction, whether other objects may rest on top of it, and
# the share of real products whose surface is printed (packaging, labels;
# 0 when left out), which the generator prints.
# Sizes follow real products (DESIGN §7 and the YCB scans in ../shared/data).
# Validated by schemas/categories.schema.json.
gopla_categories: 1
categories:
  mug:          { wordnet: mug.n.04,        size_min: [0.08, 0.08, 0.08],   size_max: [0.13, 0.10, 0.12],  anchor: true,  supports: false, aliases: [coffee mug, cup of coffee], printed: 0.3 }
  cup:          { wordnet: cup.n.01,        size_min: [0.07, 0.07, 0.07],   size_max: [0.10, 0.10, 0.12],  anchor: true,  supports: false, aliases: [paper cup], printed: 0.5 }
  teacup:       { wordnet: teacup.n.02,     size_min: [0.08, 0.08, 0.05],   size_max: [0.12, 0.10, 0.08],  anchor: true,  supports: false, printed: 0.3 }
  glass:        { wordnet: glass.n.02,      size_min: [0.06, 0.06, 0.08],   size_max: [0.09, 0.09, 0.16],  anchor: true,  supports: false, aliases: [drinking glass, tumbler] }
  wine glass:   { wordnet: wineglass.n.01,  size_min: [0.07, 0.07, 0.15],   size_max: [0.10, 0.10, 0.24],  anchor: true,  supports: false, aliases: [wineglass] }
  bowl:         { wordnet: bowl.n.03,       size_min: [0.12, 0.12, 0.05],   size_max: [0.22, 0.22, 0.10],  anchor: true,  supports: true, printed: 0.1 }
  plate:        { wordnet: plate.n.04,      size_min: [0.18, 0.18, 0.015],  size_max: [0.30, 0.30, 0.035], anchor: true,  supports: true,  aliases: [dish, dinner plate], printed: 0.1 }
  saucer:       { wordnet: saucer.n.02,     size_min: [0.12, 0.12, 0.01],   size_max: [0.17, 0.17, 0.025], anchor: true,  supports: true, printed: 0.1 }
  bottle:       { wordnet: bottle.n.01,     size_min: [0.06, 0.06, 0.15],   size_max: [0.10, 0.10, 0.32],  anchor: true,  supports: false, aliases: [water bottle], printed: 0.7 }
  can:          { wordnet: can.n.01,        size_min: [0.05, 0.05, 0.09],   size_max: [0.09, 0.09, 0.25],  anchor: true,  supports: false, aliases: [soda can, tin can], printed: 0.95 }
  jar:          { wordnet: jar.n.01,        size_min: [0.06, 0.06, 0.08],   size_max: [0.12, 0.12, 0.18],  anchor: true,  supports: false, printed: 0.6 }
  tin:          { wordnet: canister.n.02,   size_min: [0.12, 0.12, 0.04],   size_max: [0.25, 0.25, 0.10],  anchor: true,  supports: true,  aliases: [cookie tin], printed: 0.9 }
  canister:     { wordnet: canister.n.02,   size_min: [0.06, 0.06, 0.10],   size_max: [0.14, 0.14, 0.25],  anchor: true,  supports: false, aliases: [shaker], printed: 0.8 }
  cereal box:   { wordnet: cereal_box.n.01, size_min: [0.18, 0.05, 0.25],   size_max: [0.30, 0.09, 0.40],  anchor: true,  supports: false, printed: 1.0 }
  box:          { wordnet: box.n.01,        size_min: [0.05, 0.05, 0.03],   size_max: [0.40, 0.30, 0.30],  anchor: true,  supports: true, printed: 0.7 }
  milk carton:  { wordnet: carton.n.02,     size_min: [0.06, 0.06, 0.15],   size_max: [0.10, 0.10, 0.28],  anchor: true,  supports: false, aliases: [carton, juice carton], printed: 1.0 }
  dvd box:      { wordnet: case.n.05,       size_min: [0.13, 0.014, 0.19],  size_max: [0.14, 0.02, 0.20],  anchor: true,  supports: true,  aliases: [dvd case, dvd], printed: 1.0 }
  cd case:      { wordnet: case.n.05,       size_min: [0.12, 0.01, 0.12],   size_max: [0.145, 0.012, 0.125], anchor: true, supports: true, aliases: [cd, cd box], printed: 0.9 }
  book:         { wordnet: book.n.02,       size_min: [0.12, 0.18, 0.01],   size_max: [0.25, 0.32, 0.07],  anchor: true,  supports: true,  aliases: [novel, textbook], printed: 0.9 }
  notebook:     { wordnet: notebook.n.01,   size_min: [0.10, 0.15, 0.005],  size_max: [0.22, 0.30, 0.02],  anchor: true,  supports: true,  aliases: [notepad, pad], printed: 0.5 }
  laptop:       { wordnet: laptop.n.01,     size_min: [0.30, 0.20, 0.18],   size_max: [0.40, 0.28, 0.30],  anchor: true,  supports: false, aliases: [notebook computer, computer] }
  monitor:      { wordnet: monitor.n.04,    size_min: [0.45, 0.12, 0.30],   size_max: [0.70, 0.25, 0.50],  anchor: true,  supports: false, aliases: [screen, display] }
  keyboard:     { wordnet: keyboard.n.01,   size_min: [0.28, 0.10, 0.02],   size_max: [0.46, 0.17, 0.04],  anchor: true,  supports: false }
  mouse:        { wordnet: mouse.n.04,      size_min: [0.05, 0.09, 0.03],   size_max: [0.075, 0.13, 0.045], anchor: true, supports: false, aliases: [computer mouse] }
  phone:        { wordnet: telephone.n.01,  size_min: [0.065, 0.13, 0.007], size_max: [0.085, 0.17, 0.012], anchor: true, supports: false, aliases: [smartphone, cellphone, mobile phone] }
  tablet:       { wordnet: tablet.n.02,     size_min: [0.15, 0.22, 0.006],  size_max: [0.20, 0.28, 0.01],  anchor: true,  supports: true,  aliases: [ipad] }
  pen:          { wordnet: pen.n.01,        size_min: [0.009, 0.13, 0.009], size_max: [0.016, 0.15, 0.016], anchor: true, supports: false, aliases: [ballpoint], printed: 0.2 }
  pencil:       { wordnet: pencil.n.01,     size_min: [0.007, 0.15, 0.007], size_max: [0.009, 0.19, 0.009], anchor: true, supports: false, printed: 0.3 }
  spoon:        { wordnet: spoon.n.01,      size_min: [0.03, 0.14, 0.01],   size_max: [0.05, 0.20, 0.025], anchor: true,  supports: false, aliases: [teaspoon, tablespoon] }
  fork:         { wordnet: fork.n.01,       size_min: [0.02, 0.16, 0.01],   size_max: [0.03, 0.21, 0.02],  anchor: true,  supports: false }
  knife:        { wordnet: table_knife.n.01,      size_min: [0.015, 0.18, 0.008], size_max: [0.03, 0.25, 0.02],  anchor: true,  supports: false, aliases: [butter knife, table knife] }
  lamp:         { wordnet: lamp.n.02,       size_min: [0.12, 0.12, 0.25],   size_max: [0.25, 0.25, 0.50],  anchor: true,  supports: false, aliases: [desk lamp] }
  vase:         { wordnet: vase.n.01,       size_min: [0.08, 0.08, 0.15],   size_max: [0.16, 0.16, 0.35],  anchor: true,  supports: false, printed: 0.2 }
  plant pot:    { wordnet: flowerpot.n.01,  size_min: [0.09, 0.09, 0.08],   size_max: [0.20, 0.20, 0.20],  anchor: true,  supports: false, aliases: [flowerpot, plant, pot plant], printed: 0.2 }
  remote:       { wordnet: remote_control.n.01, size_min: [0.04, 0.14, 0.015], size_max: [0.06, 0.22, 0.03], anchor: true, supports: false, aliases: [remote control], printed: 0.1 }
  glasses case: { wordnet: glasses_case.n.01, size_min: [0.14, 0.05, 0.03], size_max: [0.17, 0.07, 0.045], anchor: true, supports: false, aliases: [spectacle case], printed: 0.1 }
  clock:        { wordnet: clock.n.01,      size_min: [0.08, 0.05, 0.08],   size_max: [0.20, 0.08, 0.20],  anchor: true,  supports: false, aliases: [alarm clock], printed: 0.3 }
  tissue box:   { wordnet: box.n.01,        size_min: [0.11, 0.11, 0.08],   size_max: [0.25, 0.13, 0.13],  anchor: true,  supports: true,  aliases: [tissues, kleenex], printed: 0.9 }
  toothbrush:   { wordnet: toothbrush.n.01, size_min: [0.012, 0.17, 0.015], size_max: [0.02, 0.20, 0.03],  anchor: true,  supports: false, printed: 0.2 }
  soap:         { wordnet: bar_soap.n.01,   size_min: [0.05, 0.08, 0.02],   size_max: [0.07, 0.10, 0.035], anchor: true,  supports: false, aliases: [bar of soap, soap bar], printed: 0.3 }
  candle:       { wordnet: candle.n.01,     size_min: [0.05, 0.05, 0.06],   size_max: [0.10, 0.10, 0.20],  anchor: true,  supports: false, printed: 0.1 }
  speaker:      { wordnet: loudspeaker.n.01, size_min: [0.08, 0.08, 0.12],  size_max: [0.20, 0.20, 0.30],  anchor: true,  supports: false, aliases: [loudspeaker] }
  headphones:   { wordnet: earphone.n.01,   size_min: [0.15, 0.07, 0.17],   size_max: [0.20, 0.10, 0.22],  anchor: true,  supports: false, aliases: [headset, earphones] }
  orange:       { wordnet: orange.n.01,     size_min: [0.06, 0.06, 0.06],   size_max: [0.09, 0.09, 0.09],  anchor: true,  supports: false }
  pear:         { wordnet: pear.n.01,       size_min: [0.06, 0.06, 0.08],   size_max: [0.08, 0.08, 0.12],  anchor: true,  supports: false }
  soap dish:    { wordnet: soap_dish.n.01,  size_min: [0.09, 0.12, 0.02],   size_max: [0.12, 0.15, 0.04],  anchor: true,  supports: true }
