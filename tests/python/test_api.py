# The rest of the package: plugins, validate, pipelines by name, set=, read_frame.
import numpy as np
import pytest

import gopla


def test_plugins_lists_every_kind():
    found = gopla.plugins()
    kinds = {p["kind"] for p in found}
    assert {"detector", "translator", "mapper", "planner", "cost"} <= kinds
    assert any(p["name"] == "gt_instances" for p in found)


def test_validate_reports_each_problem_with_its_line(tmp_path):
    assert gopla.validate("gopla-offline") == []
    bad = tmp_path / "bad.yaml"
    bad.write_text("gopla: 1\nname: bad\nstages:\n  - id: detect\n    kind: detector\n    plugin: no_such_plugin\n")
    found = gopla.validate(bad)
    assert found and found[0]["severity"] == "error"
    assert found[0]["line"] == 6 and "no_such_plugin" in found[0]["message"]
    assert found[0]["text"].startswith(str(bad) + ":6:")


def test_pipelines_by_name_and_by_path():
    by_name = gopla.find_pipeline("gopla-offline")
    assert by_name.endswith("pipelines/gopla-offline.yaml")
    assert gopla.find_pipeline(by_name) == by_name
    assert gopla.find_pipeline("ablations/offline_no_collision").endswith("ablations/offline_no_collision.yaml")
    assert gopla.Placer("gopla-offline").pipeline == "gopla-offline"


def test_set_overrides_parameters_and_refuses_unknown_ones(desk_frame):
    few = gopla.Placer("gopla-offline", set={"plan.hypotheses": 8, "plan.keep": 3})
    r = few.place(depth=desk_frame["depth"], K=desk_frame["K"], labels=desk_frame["labels"],
                  classes=desk_frame["classes"], support=desk_frame["support"],
                  instruction="put the mug in front of the keyboard", object="mug")
    assert len(r.candidates) <= 3
    with pytest.raises(gopla.InputError) as caught:
        gopla.Placer("gopla-offline", set={"plan.no_such_param": 1})
    assert "no_such_param" in str(caught.value)


def test_read_frame_gives_the_arrays_place_takes(desk_frame):
    assert desk_frame["depth"].dtype == np.uint16 and desk_frame["depth"].ndim == 2
    assert desk_frame["rgb"].shape == desk_frame["depth"].shape + (3,)
    assert desk_frame["K"].shape == (3, 3) and desk_frame["K"][2, 2] == 1
    assert desk_frame["labels"].shape == desk_frame["depth"].shape
    assert "keyboard" in desk_frame["classes"].values()
    with pytest.raises(gopla.InputError):
        gopla.read_frame("/no/such/scene")
