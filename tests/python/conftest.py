# Shared fixtures of the Python tests: the package from the build tree, one
# offline placer, the bundled desk rendered once into a scene directory.
import os
import pathlib
import subprocess

import pytest

import gopla

SOURCE = pathlib.Path(__file__).resolve().parents[2]
GOPLA_BIN = os.environ.get("GOPLA_BIN", str(SOURCE / "build/bin/gopla"))
SHARED_DATA = pathlib.Path(os.environ.get("GOPLA_SHARED_DATA", SOURCE.parent / "shared" / "data"))


def run_gopla(*args):
    """The gopla command; its exit status and output."""
    done = subprocess.run([GOPLA_BIN, *map(str, args)], capture_output=True, text=True)
    return done.returncode, done.stdout + done.stderr


@pytest.fixture(scope="session")
def placer():
    return gopla.Placer("gopla-offline")


@pytest.fixture(scope="session")
def desk_scene(tmp_path_factory):
    """data/demo/desk.yaml rendered into a scene directory."""
    out = tmp_path_factory.mktemp("desk") / "scene"
    status, text = run_gopla("scene", "render", SOURCE / "data/demo/desk.yaml", "--out", out)
    assert status == 0, text
    return out


@pytest.fixture(scope="session")
def desk_frame(desk_scene):
    return gopla.read_frame(desk_scene)


@pytest.fixture(scope="session")
def real_frame_file():
    pcd = SHARED_DATA / "real/mosd/test62.pcd"
    if not pcd.exists():
        pytest.skip(f"SKIPPED: no shared data at {SHARED_DATA}")
    return pcd
