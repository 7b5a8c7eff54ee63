# The offline pipeline without the TSDF collision guidance: poses follow the
# affordance map and the support alone; only the exact check at the end keeps
# them out of objects. Measures what the collision term buys.
gopla: 1
extends: ../gopla-offline.yaml
name: offline-no-collision
stages:
  - id: plan
    costs:
      - { id: tsdf_collision, remove: true }
