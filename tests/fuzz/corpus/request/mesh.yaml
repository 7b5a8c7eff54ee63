instruction: "in front of the keyboard"
scene: ../desk.pcd
object: meshes/mug.obj
