"""gopla for Python: place an object where an instruction says, in an RGB-D
frame held in memory.

    import gopla
    placer = gopla.Placer("gopla-offline", set={"plan.hypotheses": 120})
    r = placer.place(rgb=rgb, depth=depth, K=K, instruction="put the mug in front of the bowl",
                     object="mug")
    if r.placed:
        T_CO = r.pose.T_CO          # 4x4 numpy array: the mesh file's frame in the camera frame

See docs/python.md for every argument, the result and the errors.
"""

import json as _json

import numpy as _np

from . import _gopla
from ._gopla import Error, InputError

__all__ = ["Placer", "Result", "Pose", "Error", "InputError", "Infeasible", "plugins", "validate",
           "read_frame", "find_pipeline", "data_directory"]


class Infeasible(Error):
    """The request is well-formed but cannot be satisfied in this scene
    (``status`` says why: "no_free_space", "anchor_not_found", ...)."""

    def __init__(self, status, note="", result=None):
        super().__init__(f"{status}: {note}" if note else status)
        self.status = status
        self.note = note
        self.result = result


class Pose:
    """The chosen pose. ``T_CO`` is the pose of the object's mesh file frame
    in the camera's optical frame (``frame_id``); ``position`` and
    ``quaternion`` (x, y, z, w) are the same as a geometry_msgs/Pose."""

    def __init__(self, j):
        self.frame_id = j["frame"]
        self.T_CO = _np.array(j["T_CO"], dtype=float)
        self.position = _np.array(j["position"], dtype=float)
        self.quaternion = _np.array(j["quaternion"], dtype=float)
        self.support_frame_id = j["support_frame"]
        self.T_SO = _np.array(j["T_SO"], dtype=float)
        self.x, self.y, self.yaw, self.z = j["x"], j["y"], j["yaw"], j["z"]
        self.resting_offset = j["resting_offset"]
        self.candidate = j["candidate"]
        # The share of the footprint over table the camera saw (None: the
        # planner did not measure it, e.g. without its exact check).
        self.seen_support = j.get("seen_support")

    def __repr__(self):
        p = ", ".join(f"{v:.4f}" for v in self.position)
        return f"Pose(frame_id={self.frame_id!r}, position=[{p}])"


class Result:
    """One placement: ``status`` ("placed" or why not), ``plans``,
    ``detections``, ``candidates`` (with their cost breakdown), ``timings``
    (stage -> ms), ``total_ms``; ``pose`` raises Infeasible when not placed;
    ``json`` is the whole result JSON (the same as ``gopla place --out``)."""

    def __init__(self, j):
        self.json = j
        self.status = j["status"]
        self.placed = bool(j["placed"])
        self.note = j.get("note", "")
        self.plans = j.get("plans", {}).get("plans", [])
        self.detections = j.get("detections", {}).get("objects", [])
        self.candidates = j.get("candidates", [])
        self.cost_terms = j.get("cost_terms", {})
        self.timings = {t["stage"]: t["ms"] for t in j.get("timings", [])}
        self.total_ms = j.get("total_ms", 0.0)
        self.T_CS = _np.array(j["T_CS"], dtype=float) if "T_CS" in j else None
        # The plans the pose does not satisfy (planner on_unsatisfiable), in words.
        self.unsatisfied = j.get("unsatisfied", [])
        self._pose = Pose(j["pose"]) if self.placed and "pose" in j else None
        # Not placed, but a pose anyway: "unsatisfiable" keeps the best partial one.
        self.partial_pose = Pose(j["pose"]) if not self.placed and "pose" in j else None

    @property
    def pose(self):
        if self._pose is None:
            raise Infeasible(self.status, self.note, self)
        return self._pose

    def __repr__(self):
        return f"Result(status={self.status!r}, total_ms={self.total_ms:.1f})"


def _object_args(object):
    """(name, vertices, faces) for a mesh file, a category or (vertices, faces)."""
    if isinstance(object, str):
        return object, None, None
    if hasattr(object, "__fspath__"):
        return str(object.__fspath__()), None, None
    if isinstance(object, (tuple, list)) and len(object) in (2, 3):
        name = object[2] if len(object) == 3 else ""
        if not isinstance(name, str):
            raise InputError("object: the third item of (vertices, faces, category) must be a str")
        return name, object[0], object[1]
    raise InputError("object: expected a mesh file, a category name, or (vertices, faces)")


class Placer:
    """A loaded pipeline. ``pipeline`` is a YAML file or a pipeline's name
    ("gopla-offline") from gopla's data folder; ``set`` overrides parameters
    like ``--set`` ({"plan.hypotheses": 120}); ``plugin_path`` adds plugin
    folders or libraries. One Placer may be used from one thread at a time;
    the GIL is released while it places."""

    def __init__(self, pipeline="gopla-offline", set=None, plugin_path=()):
        self._placer = _gopla._Placer(str(pipeline), dict(set or {}), [str(p) for p in plugin_path])

    @property
    def pipeline(self):
        return self._placer.pipeline_name

    @property
    def pipeline_file(self):
        return self._placer.pipeline_file

    def place(self, *, depth, K, instruction, object, rgb=None, depth_scale=0.001, labels=None,
              classes=None, support=0, T_world_camera=None, name="", reference="", timeout_ms=0):
        """Places ``object`` in the frame (nothing is written to disk).

        depth: (H, W) uint16 in depth units (``depth_scale`` metres each,
        default millimetres) or float32/float64 in metres (NaN, 0 = no depth);
        K: 3x3 pinhole matrix; rgb: (H, W, 3) uint8 or None; labels: (H, W)
        integer instance ids (0 = none) with ``classes`` {id: name} and
        ``support`` (the support's id) for labelled frames; T_world_camera: 4x4
        or None; name: what messages call the frame; reference: a reference
        arrangement to copy (a layout, a sample folder, an image; the
        translator reads it instead of, or with, the instruction, which may
        then be ""). Any strides (views,
        slices) are read in place. Returns a Result; raises InputError naming
        the argument at fault."""
        arrays = _gopla._FrameArrays()
        arrays.rgb, arrays.depth, arrays.K = rgb, depth, K
        arrays.depth_scale = float(depth_scale)
        arrays.labels, arrays.classes, arrays.T_world_camera = labels, classes, T_world_camera
        if not isinstance(support, int) or isinstance(support, bool):
            raise InputError("support: expected an int instance id (0 = unknown)")
        obj, vertices, faces = _object_args(object)
        return Result(_json.loads(self._placer.place_frame(
            arrays, support, str(name), str(instruction), str(reference), obj, vertices, faces,
            float(timeout_ms))))

    def place_scene(self, scene, *, instruction, object, objects="", reference="", timeout_ms=0):
        """Places on a scene on disk (a scene directory or an organized PCD),
        as ``gopla place`` does (``reference`` as ``--reference``)."""
        obj, vertices, faces = _object_args(object)
        return Result(_json.loads(self._placer.place_scene(
            str(scene), str(objects), str(instruction), str(reference), obj, vertices, faces,
            float(timeout_ms))))


def plugins(plugin_path=()):
    """Every plugin gopla finds: [{name, kind, version, doc, params, ...}]."""
    return _json.loads(_gopla._plugins([str(p) for p in plugin_path]))


def validate(pipeline, set=None, plugin_path=()):
    """Checks a pipeline file (or name) without building it: a list of
    {severity, file, line, column, message, text}, empty when it is valid."""
    return _json.loads(_gopla._validate(str(pipeline), dict(set or {}), [str(p) for p in plugin_path]))


def read_frame(scene, objects=""):
    """A scene on disk (directory or organized PCD) as the arrays
    ``Placer.place`` takes: {rgb, depth, depth_scale, K, labels, classes,
    support, T_world_camera}."""
    return _gopla._read_frame(str(scene), str(objects))


def find_pipeline(name):
    """The file of a pipeline given by path or name."""
    return _gopla._find_pipeline(str(name))


def data_directory():
    """gopla's data folder (pipelines/, data/, models/): PREFIX/share/gopla."""
    return _gopla._data_directory()
