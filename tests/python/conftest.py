"""Shared fixtures: coarse meshes so that the whole suite stays well under a minute on 2 cores."""
import os
import tempfile

import pytest

import capsflow

# Runs start settled by default: their rest states go to a temporary cache, not the user's home
# (CTest sets one in the build tree).
os.environ.setdefault("CAPSFLOW_CACHE_DIR", tempfile.mkdtemp(prefix="capsflow-cache-"))

# The tiny run configuration of the Python-vs-CLI comparison (and of the stepper tests).
TINY_OVERRIDES = [
    "mesh.membrane_level=1",
    "mesh.sphere_level=0",
    "time.dt=1e-4",
    "time.t_end=0.005",
    "output.trajectory_every=5",
    "output.snapshot_every=25",
    "output.fit_window=[0.0,0.005]",
]


@pytest.fixture(scope="session")
def tiny_config():
    return capsflow.Config("", TINY_OVERRIDES)


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("CAPSFLOW_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("CAPSFLOW_CLI (path of the capsflow binary) is not set; CTest sets it")
    return path
