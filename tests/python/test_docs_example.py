# The complete example of docs/python.md, run as it is written: the mug on the
# real frame test62, from arrays in memory, with the pose `gopla place` gives.
import json
import os
import re

import numpy as np

from conftest import SOURCE, SHARED_DATA, run_gopla


def example_code():
    text = (SOURCE / "docs/python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert blocks, "docs/python.md has no python block"
    return blocks[0]


def test_the_documented_example_places_as_the_command_does(real_frame_file, tmp_path, capsys):
    os.environ["GOPLA_SHARED_DATA"] = str(SHARED_DATA)
    scope = {}
    exec(compile(example_code(), "docs/python.md", "exec"), scope)
    r = scope["r"]
    assert r.placed, r.status
    out = tmp_path / "62.json"
    status, text = run_gopla("place", "--pipeline", "gopla-offline", "--scene", real_frame_file,
                             "--object", SHARED_DATA / "meshes/ycb/mug/mesh.obj",
                             "--instruction", "put the mug in front of the bowl", "--out", out)
    assert status == 0, text
    cli = json.loads(out.read_text())
    np.testing.assert_allclose(r.pose.T_CO, np.array(cli["pose"]["T_CO"]), atol=1e-9)
    assert r.plans[0]["anchor"] == 15 and r.plans[0]["relation"] == "front"
    assert "T_CO" in capsys.readouterr().out
