instruction: put the mug left of the bowl
scene: scene
object: mug
objects: objects.yaml
options: {plan.hypotheses: 60}
