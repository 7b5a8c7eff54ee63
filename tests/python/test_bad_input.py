# Bad arrays and arguments: a gopla.InputError that names the argument, never a crash.
import numpy as np
import pytest

import gopla

INSTRUCTION = "put the mug in front of the keyboard"


@pytest.fixture
def args(desk_frame):
    return dict(rgb=desk_frame["rgb"], depth=desk_frame["depth"], K=desk_frame["K"].copy(),
                labels=desk_frame["labels"], classes=dict(desk_frame["classes"]), support=desk_frame["support"],
                instruction=INSTRUCTION, object="mug")


def refused(placer, args, **change):
    args = {**args, **change}
    with pytest.raises(gopla.InputError) as caught:
        placer.place(**args)
    return str(caught.value)


def test_wrong_dtypes(placer, args):
    assert "depth: dtype int32" in refused(placer, args, depth=args["depth"].astype(np.int32))
    assert "rgb: dtype float32; expected uint8" in refused(placer, args, rgb=args["rgb"].astype(np.float32))
    assert "labels: dtype float64" in refused(placer, args, labels=args["labels"].astype(np.float64))


def test_wrong_shapes(placer, args):
    assert "depth: expected shape (H, W), got (480, 640, 1)" in refused(placer, args, depth=args["depth"][..., None])
    assert "rgb: expected shape (H, W, 3), got (480, 640, 4)" in refused(
        placer, args, rgb=np.zeros((480, 640, 4), np.uint8))
    assert "K: expected shape (3, 3), got (2, 3)" in refused(placer, args, K=args["K"][:2])
    assert "depth: expected a numpy.ndarray, got <class 'list'>" in refused(placer, args, depth=[[1, 2], [3, 4]])


def test_colour_and_depth_of_different_sizes(placer, args):
    assert "rgb: 240x320 (H x W), the depth is 480x640" in refused(placer, args, rgb=args["rgb"][::2, ::2])
    assert "labels: 480x320 (H x W), the depth is 480x640" in refused(placer, args, labels=args["labels"][:, ::2])


def test_a_zero_or_missing_focal_length(placer, args):
    K = args["K"].copy()
    K[0, 0] = 0
    assert "K: the focal lengths fx = K[0, 0] and fy = K[1, 1] must be positive" in refused(placer, args, K=K)
    K = args["K"].copy()
    K[1, 1] = np.nan
    assert "K: holds NaN or infinity" in refused(placer, args, K=K)
    K = args["K"].copy()
    K[0, 1] = 3
    assert "K: expected a pinhole matrix" in refused(placer, args, K=K)
    K = args["K"].copy()
    K[0, 0] = 1e12
    assert "'camera.fx' 1e+12 gives a field of view" in refused(placer, args, K=K)


def test_nan_depth(placer, args):
    nan = np.full(args["depth"].shape, np.nan, np.float32)
    assert "no valid depth (every pixel is 0)" in refused(placer, args, depth=nan)
    # Some NaN is only missing depth.
    some = args["depth"].astype(np.float32) / 1000
    some[:100] = np.nan
    assert placer.place(**{**args, "depth": some}).placed


def test_labels_and_classes_that_do_not_agree(placer, args):
    assert "class 'ghost' names instance 99, which has no pixel" in refused(
        placer, args, classes={**args["classes"], 99: "ghost"})
    assert "classes: given without labels" in refused(placer, args, labels=None)
    assert "classes: expected int ids and str names" in refused(placer, args, classes={"2": "book"})
    assert "labels: instance id -3 at pixel (0, 0)" in refused(
        placer, args, labels=np.full(args["depth"].shape, -3, np.int32))
    assert "the support is instance 77" in refused(placer, args, support=77)
    assert "support: expected an int" in refused(placer, args, support="table")


def test_a_mesh_with_no_faces_or_bad_indices(placer, args):
    v = np.zeros((4, 3))
    assert "object: the mesh has no faces" in refused(placer, args, object=(v, np.zeros((0, 3), np.int64)))
    assert "object: face 0 names vertex 9 of 4" in refused(placer, args, object=(v, np.array([[0, 1, 9]])))
    assert "object: faces must be an (M, 3) array of integer" in refused(placer, args, object=(v, np.zeros((1, 3))))
    assert "object: vertices must be an (N, 3) array" in refused(placer, args, object=(np.zeros((4, 2)), [[0, 1, 2]]))
    assert "object: expected a mesh file, a category name, or (vertices, faces)" in refused(placer, args, object=42)
    assert "unicorn" in refused(placer, args, object="unicorn")


def test_other_arguments(placer, args):
    assert "depth_scale" in refused(placer, args, depth_scale=0)
    assert "timeout_ms: must be 0 (none) or positive" in refused(placer, args, timeout_ms=-1)
    assert "T_world_camera: expected shape (4, 4)" in refused(placer, args, T_world_camera=np.eye(3))
    with pytest.raises(TypeError):
        placer.place(depth=args["depth"])  # K, instruction, object missing


def test_a_reference_that_is_not_there(placer, args, desk_scene):
    # The request's reference reaches the translator (rule_based's nested reference translator).
    assert "/no/such/reference: no such reference scene" in refused(placer, args, reference="/no/such/reference")
    with pytest.raises(gopla.InputError) as caught:
        placer.place_scene(desk_scene, instruction="", object="mug", reference="/no/such/reference")
    assert "/no/such/reference: no such reference scene" in str(caught.value)


def test_a_pipeline_that_is_not_there():
    with pytest.raises(gopla.InputError) as caught:
        gopla.Placer("no-such-pipeline")
    assert "no-such-pipeline: no such pipeline file, nor a pipeline of that name in" in str(caught.value)
    assert "gopla-offline" in str(caught.value)  # the names there are
