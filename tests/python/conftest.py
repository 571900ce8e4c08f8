"""Shared fixtures of the Python tests: the module built in the build tree
(PYTHONPATH, set by ctest), the command line binary and the bundled meshes."""
import os

import numpy as np
import pytest

import ccbn

ASSETS = os.environ.get("CCBN_ASSETS", os.path.join(os.path.dirname(__file__), "..", "..", "assets"))
CCBN_BINARY = os.environ.get("CCBN_BINARY", "")


@pytest.fixture(scope="session")
def sphere():
    return ccbn.load_mesh(os.path.join(ASSETS, "sphere966.off"))


@pytest.fixture(scope="session")
def bunny():
    return ccbn.load_mesh(os.path.join(ASSETS, "bunny00.off"))


def read_ply(path):
    """The binary little-endian PLY ccbn sample writes, as a structured array."""
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode()
    assert "binary_little_endian" in header
    fields = [line.split() for line in header.splitlines() if line.startswith("property")]
    dtype = np.dtype([(f[2], "<f8" if f[1] == "double" else "<i4") for f in fields])
    return np.frombuffer(data[end:], dtype=dtype)
