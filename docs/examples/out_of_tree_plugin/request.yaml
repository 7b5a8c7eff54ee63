# The paper's running example: a left-handed person asks where the pen goes.
instruction: I am left-handed, help me place the pen.
scene: scene.yaml        # relative to this file
object: pen              # a category the example plugins know the size of
