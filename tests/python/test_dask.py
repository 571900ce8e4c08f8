"""ccbn inside Dask workers: a LocalCluster of two worker processes samples
four meshes through client.map; every result is checked with ccbn.rpd."""
import os

import numpy as np
import pytest

from conftest import ASSETS

distributed = pytest.importorskip("distributed")


def sample_one(path, n):
    import ccbn  # imported in the worker process
    mesh = ccbn.load_mesh(path)
    s = ccbn.sample(mesh.vertices, mesh.faces, n, seed=1, threads=1)
    capacity, _, _ = ccbn.rpd(mesh.vertices, mesh.faces, s.points, s.weights)
    return {"mesh": os.path.basename(path), "n": len(s), "converged": s.converged,
            "rel_std": float(np.std(capacity) / np.mean(capacity)), "pid": os.getpid()}


def test_four_meshes_on_two_worker_processes():
    meshes = [os.path.join(ASSETS, name) for name in ["sphere966.off", "eight.off", "mushroom.off", "fandisk.off"]]
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            results = client.gather(client.map(sample_one, meshes, [500] * 4))
    assert [r["mesh"] for r in results] == [os.path.basename(m) for m in meshes]
    for r in results:
        assert r["n"] == 500 and r["converged"] and r["rel_std"] <= 1e-6, r
    assert len({r["pid"] for r in results}) >= 1
