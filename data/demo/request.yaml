# Place a mug where a right-handed person reaches for it: right of the keyboard.
instruction: Put the mug to the right of the keyboard, I am right-handed.
scene: desk.yaml
object: mug
