# Placing from NumPy arrays: the pose the files give, every form of depth and
# object, the result as Python objects, the GIL released while placing.
import threading
import time

import numpy as np
import pytest

import gopla

INSTRUCTION = "put the mug in front of the keyboard"


def frame_args(frame):
    return dict(rgb=frame["rgb"], depth=frame["depth"], K=frame["K"], labels=frame["labels"],
                classes=frame["classes"], support=frame["support"])


def test_arrays_give_the_pose_the_scene_files_give(placer, desk_scene, desk_frame):
    from_files = placer.place_scene(desk_scene, instruction=INSTRUCTION, object="mug")
    from_arrays = placer.place(**frame_args(desk_frame), instruction=INSTRUCTION, object="mug")
    assert from_files.placed and from_arrays.placed, (from_files.status, from_arrays.status)
    np.testing.assert_allclose(from_arrays.pose.T_CO, from_files.pose.T_CO, atol=1e-9)
    assert from_arrays.plans[0]["anchor_class"] == "keyboard"
    assert from_arrays.plans[0]["relation"] == "front"
    assert from_arrays.json["request"]["frame"] == "in memory"


def test_the_result_is_python_objects(placer, desk_frame):
    r = placer.place(**frame_args(desk_frame), instruction=INSTRUCTION, object="mug", name="desk_cam")
    assert r.status == "placed" and r.placed
    pose = r.pose
    assert pose.T_CO.shape == (4, 4) and pose.frame_id == "camera"
    np.testing.assert_allclose(pose.position, pose.T_CO[:3, 3])
    x, y, z, w = pose.quaternion
    assert abs(np.linalg.norm(pose.quaternion) - 1) < 1e-9
    # The rotation of the quaternion is the rotation of T_CO.
    R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                  [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                  [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    np.testing.assert_allclose(R, pose.T_CO[:3, :3], atol=1e-9)
    # In front of the keyboard, on open desk the camera saw.
    assert 0.75 <= pose.seen_support <= 1
    assert r.candidates and "costs" in r.candidates[0]
    assert set(r.timings) == {"detect", "translate", "map", "plan"}
    assert all(ms >= 0 for ms in r.timings.values())
    assert {d["class"] for d in r.detections} >= {"keyboard", "monitor"}
    assert r.json["request"]["scene"] == "desk_cam"


def test_float_metres_and_uint16_millimetres_are_the_same_frame(placer, desk_frame):
    args = frame_args(desk_frame)
    mm = placer.place(**args, instruction=INSTRUCTION, object="mug")
    metres = desk_frame["depth"].astype(np.float32) / 1000
    metres[desk_frame["depth"] == 0] = np.nan
    args["depth"] = metres
    m = placer.place(**args, instruction=INSTRUCTION, object="mug")
    np.testing.assert_allclose(m.pose.T_CO, mm.pose.T_CO, atol=1e-9)


def test_views_are_read_in_place_whatever_their_strides(placer, desk_frame):
    args = frame_args(desk_frame)
    contiguous = placer.place(**args, instruction=INSTRUCTION, object="mug")
    # The same pixels behind other layouts: a BGR buffer read backwards, a
    # Fortran-ordered depth, labels as int64.
    bgr = np.ascontiguousarray(desk_frame["rgb"][..., ::-1])
    args["rgb"] = bgr[..., ::-1]
    args["depth"] = np.asfortranarray(desk_frame["depth"])
    args["labels"] = desk_frame["labels"].astype(np.int64)
    assert not args["rgb"].flags.c_contiguous and not args["depth"].flags.c_contiguous
    strided = placer.place(**args, instruction=INSTRUCTION, object="mug")
    np.testing.assert_allclose(strided.pose.T_CO, contiguous.pose.T_CO, atol=1e-9)


def test_an_object_given_as_vertices_and_faces(placer, desk_frame):
    # A 6 cm cube standing on its face, centred on the origin of its own frame.
    v = np.array([[x, y, z] for z in (0, 0.06) for y in (-0.03, 0.03) for x in (-0.03, 0.03)])
    f = np.array([[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4],
                  [2, 6, 3], [3, 6, 7], [0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]])
    r = placer.place(**frame_args(desk_frame), instruction="put the box in front of the keyboard",
                     object=(v, f, "box"))
    assert r.placed, r.status
    # T_CO poses the caller's own frame: its origin (the cube's bottom centre)
    # sits on the table, 0 to 2 cm above the support plane (the planner's drop).
    T_SC = np.linalg.inv(r.T_CS)
    bottom = T_SC @ r.pose.T_CO @ np.array([0, 0, 0, 1.0])
    assert -0.005 < bottom[2] < 0.02, bottom


def test_an_unplaceable_request_is_a_result_whose_pose_raises(placer, desk_frame):
    r = placer.place(**frame_args(desk_frame), instruction="put the mug left of the piano", object="mug")
    assert not r.placed and r.status == "anchor_not_found"
    with pytest.raises(gopla.Infeasible) as caught:
        _ = r.pose
    assert caught.value.status == "anchor_not_found"
    assert isinstance(caught.value, gopla.Error)


def test_the_gil_is_released_while_placing(placer, desk_frame):
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    started = time.perf_counter()
    try:
        r = placer.place(**frame_args(desk_frame), instruction=INSTRUCTION, object="mug")
    finally:
        done.set()
        counter.join()
    finished = time.perf_counter()
    assert r.placed
    # The other thread ran during the placement, not only before and after it.
    during = [t for t in ticks if started + 0.2 * (finished - started) < t < finished - 0.2 * (finished - started)]
    assert during, f"no tick during the {1000 * (finished - started):.0f} ms placement"
