"""The ccbn Python module: arrays, identity with the command line, exact
capacities by an independent diagram, barycentric coordinates, progress and
cancellation, the GIL, every error."""
import os
import subprocess
import threading
import time
import _thread

import numpy as np
import pytest

import ccbn
from conftest import ASSETS, CCBN_BINARY, read_ply


def test_mesh_arrays_are_views_of_the_file(sphere):
    assert sphere.vertices.shape == (926, 3) and sphere.vertices.dtype == np.float64
    assert sphere.faces.shape == (1848, 3) and sphere.faces.dtype == np.int32
    assert sphere.density is None
    assert not sphere.vertices.flags.owndata  # a view, no copy
    assert sphere.faces.min() == 0 and sphere.faces.max() == 925


def test_sample_shapes_and_dtypes(sphere):
    s = ccbn.sample(sphere.vertices, sphere.faces, 200, seed=3)
    assert len(s) == 200 and s.converged and s.message == ""
    for name, shape, dtype in [("points", (200, 3), np.float64), ("face", (200,), np.int32),
                               ("barycentric", (200, 3), np.float64), ("weights", (200,), np.float64),
                               ("capacity", (200,), np.float64), ("target", (200,), np.float64)]:
        array = getattr(s, name)
        assert array.shape == shape and array.dtype == dtype, name
    assert s.point_class is None
    assert s.report["n"] == 200 and s.report["method"] == "ccbn" and s.report["converged"]


def test_same_seed_same_bits_as_the_command_line(sphere, tmp_path):
    out = tmp_path / "cli.ply"
    subprocess.run([CCBN_BINARY, "sample", os.path.join(ASSETS, "sphere966.off"), "-n", "300", "--seed", "5",
                    "--max-vertex-iterations", "15", "-o", str(out), "--quiet"], check=True)
    rows = read_ply(out)
    s = ccbn.sample(sphere.vertices, sphere.faces, 300, seed=5, max_vertex_iterations=15)
    assert np.array_equal(np.stack([rows["x"], rows["y"], rows["z"]], axis=1), s.points)
    assert np.array_equal(rows["weight"], s.weights)
    assert np.array_equal(rows["face"], s.face)
    assert np.array_equal(rows["u"], s.barycentric[:, 1]) and np.array_equal(rows["v"], s.barycentric[:, 2])


def test_capacities_hold_by_an_independent_diagram(bunny):
    s = ccbn.sample(bunny.vertices, bunny.faces, 2000, seed=1, capacity_tol=1e-7)
    capacity, valence, pairs = ccbn.rpd(bunny.vertices, bunny.faces, s.points, s.weights)
    assert s.converged
    assert np.std(capacity) / np.mean(capacity) <= 1e-7
    assert np.max(np.abs(capacity - s.target) / s.target) <= 1e-5
    assert valence.dtype == np.int32 and pairs.shape[1] == 2 and valence.sum() == 2 * len(pairs)


def test_barycentric_coordinates_rebuild_the_points(bunny):
    s = ccbn.sample(bunny.vertices, bunny.faces, 1000, seed=2, method="poisson")
    V, F = bunny.vertices, bunny.faces
    corners = V[F[s.face]]  # (n, 3 corners, 3)
    rebuilt = np.einsum("nk,nkd->nd", s.barycentric, corners)
    diagonal = np.linalg.norm(V.max(axis=0) - V.min(axis=0))
    assert np.max(np.abs(rebuilt - s.points)) <= 1e-12 * diagonal
    assert np.all(s.barycentric >= -1e-9) and np.allclose(s.barycentric.sum(axis=1), 1, atol=1e-12)


def test_progress_sees_steps_and_can_cancel(sphere):
    seen = []
    s = ccbn.sample(sphere.vertices, sphere.faces, 300, progress=lambda phase, step, std: seen.append((phase, step, std)))
    assert s.converged and len(seen) > 10 and seen[-1][0] == "done"
    steps = []
    cancelled = ccbn.sample(sphere.vertices, sphere.faces, 300,
                            progress=lambda phase, step, std: steps.append(step) or len(steps) < 4)
    assert not cancelled.converged and "cancelled" in cancelled.message and len(steps) == 5  # 4 steps, then the stop
    assert cancelled.points.shape == (300, 3)
    with pytest.raises(ccbn.CancelledError):
        ccbn.sample(sphere.vertices, sphere.faces, 300, method="cvt", progress=lambda *a: False)


def test_an_exception_in_progress_propagates(sphere):
    def boom(phase, step, std):
        raise ZeroDivisionError("from the callback")
    with pytest.raises(ZeroDivisionError):
        ccbn.sample(sphere.vertices, sphere.faces, 300, progress=boom)


def test_ctrl_c_interrupts_within_a_step(bunny):
    timer = threading.Timer(0.5, _thread.interrupt_main)
    start = time.time()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        ccbn.sample(bunny.vertices, bunny.faces, 30000, seed=1, threads=1)
    assert time.time() - start < 10


def test_other_python_threads_run_while_sampling(bunny):
    ticks = [0]
    running = [True]

    def count():
        while running[0]:
            ticks[0] += 1
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    start = time.time()
    ccbn.sample(bunny.vertices, bunny.faces, 4000, seed=1)
    elapsed = time.time() - start
    running[0] = False
    counter.join()
    assert ticks[0] > 0.3 * elapsed / 0.001 * 0.1  # the counter kept its pace (loosely: sleeps are coarse)


def test_methods_classes_features_and_density(sphere):
    V, F = sphere.vertices, sphere.faces
    for method in ["cvt", "capcvt", "poisson", "random"]:
        s = ccbn.sample(V, F, 100, method=method)
        assert s.points.shape == (100, 3) and s.method == method
    s = ccbn.sample(V, F, 300, classes=[1, 2], class_shares=[2, 1])
    assert s.point_class is not None and np.bincount(s.point_class).tolist() == [200, 100]
    ratio = s.target[s.point_class == 1].mean() / s.target[s.point_class == 0].mean()
    assert abs(ratio - 2) < 1e-12
    rho = ccbn.density(V, F, "curvature")
    assert rho.shape == (926,) and np.all(rho > 0)
    heavy = np.where(V[:, 2] > 0, 4.0, 1.0)
    s = ccbn.sample(V, F, 400, density=heavy)
    assert np.sum(s.points[:, 2] > 0) > 2.5 * np.sum(s.points[:, 2] <= 0)
    with pytest.warns(UserWarning):
        flat_V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=np.float64)
        ccbn.sample(flat_V, np.array([[0, 1, 2], [0, 2, 3]]), 10, density="lfs")


def test_analyze_returns_numbers_and_arrays(sphere):
    s = ccbn.sample(sphere.vertices, sphere.faces, 300)
    a = ccbn.analyze(sphere.vertices, sphere.faces, s.points, s.weights)
    assert a["points"] == 300 and a["capacity_rel_std"] < 1e-6
    assert isinstance(a["spectrum"]["radial_power"], np.ndarray)


@pytest.mark.parametrize("call, error, words", [
    (lambda V, F: ccbn.sample(V[:, :2], F, 10), ValueError, "V: must have shape (k, 3)"),
    (lambda V, F: ccbn.sample(V.astype(np.int64), F, 10), ValueError, "must hold floats"),
    (lambda V, F: ccbn.sample(np.where(np.arange(len(V))[:, None] == 3, np.nan, V), F, 10), ValueError, "not finite"),
    (lambda V, F: ccbn.sample(V, F + 1000, 10), ValueError, "refers to vertex"),
    (lambda V, F: ccbn.sample(V, F.astype(np.float64), 10), ValueError, "must hold integers"),
    (lambda V, F: ccbn.sample(V, F, 0), ValueError, "at least 1"),
    (lambda V, F: ccbn.sample(V, F, 10**11), ValueError, "n: 100000000000 points are more than ccbn takes (at most 20000000)"),
    (lambda V, F: ccbn.sample(V, F, -10**30), ValueError, "at least 1"),
    (lambda V, F: ccbn.remesh(V, F, 10**11), ValueError, "more than ccbn takes"),
    (lambda V, F: ccbn.sample(V, F, 10.0), TypeError, "n must be a whole number, not float"),
    (lambda V, F: ccbn.sample(V, F, True), TypeError, "not bool"),
    (lambda V, F: ccbn.sample(V, F, 10, method="magic"), ValueError, "unknown method"),
    (lambda V, F: ccbn.sample(V, F, 10, density=np.ones(3)), ValueError, "density: has 3 values"),
    (lambda V, F: ccbn.sample(V, F, 10, density=-np.ones(len(V))), ValueError, "not a positive"),
    (lambda V, F: ccbn.sample(V, F, 10, method="cvt", classes=[1, 2]), ValueError, "needs --method ccbn"),
    (lambda V, F: ccbn.sample(V, F, 10, features=np.array([[0, 999999]])), ValueError, "out of range"),
    (lambda V, F: ccbn.sample(V, F, 10, max_weight_iterations=0), ValueError, "at least 1"),
    (lambda V, F: ccbn.sample(V, F, 10, vertex_step="newton"), ValueError, "lloyd or lbfgs"),
    (lambda V, F: ccbn.sample(V, F, 10, threads=0), ValueError, "at least 1"),
    (lambda V, F: ccbn.sample(V, F, 10, no_such_option=1), TypeError, "sample() got an unexpected keyword argument 'no_such_option'"),
    (lambda V, F: ccbn.remesh(V, F, 10, no_such_option=1), TypeError, "remesh() got an unexpected keyword argument 'no_such_option'"),
    (lambda V, F: ccbn.rpd(V, F, np.zeros((0, 3))), ValueError, "at least one point"),
    (lambda V, F: ccbn.load_mesh("/no/such/mesh.off"), FileNotFoundError, "no such file"),
    (lambda V, F: ccbn.load_mesh(ASSETS), OSError, "is a directory"),
])
def test_bad_input_raises_with_the_reason(sphere, call, error, words):
    with pytest.raises(error) as raised:
        call(sphere.vertices, sphere.faces)
    assert words in str(raised.value)


def test_a_malformed_file_is_a_value_error(tmp_path):
    path = tmp_path / "bad.off"
    path.write_text("OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n")
    with pytest.raises(ValueError, match="not a finite number"):
        ccbn.load_mesh(str(path))


def read_off(path):
    lines = open(path).read().split("\n")
    nv, nf, _ = map(int, lines[1].split())
    V = np.array([list(map(float, l.split())) for l in lines[2:2 + nv]])
    F = np.array([list(map(int, l.split()[1:])) for l in lines[2 + nv:2 + nv + nf]], dtype=np.int32)
    return V, F


def test_remesh_gives_the_command_lines_mesh(sphere, tmp_path):
    out = tmp_path / "remesh.off"
    subprocess.run([CCBN_BINARY, "remesh", os.path.join(ASSETS, "sphere966.off"), "-n", "400", "--seed", "4",
                    "-o", str(out), "--quiet"], check=True)
    V, F = read_off(out)
    r = ccbn.remesh(sphere.vertices, sphere.faces, 400, seed=4)
    assert np.array_equal(V, r.V) and np.array_equal(F, r.F)
    assert r.F.dtype == np.int32 and r.F.shape == (2 * 400 - 4, 3)  # closed, genus 0: F = 2V - 4
    report = r.report
    assert report["topology_kept"] and report["output"]["genus"] == 0 and report["output"]["watertight"]
    # Triangles turn outward on the sphere around the origin.
    normals = np.cross(r.V[r.F[:, 1]] - r.V[r.F[:, 0]], r.V[r.F[:, 2]] - r.V[r.F[:, 0]])
    assert np.all(np.einsum("ij,ij->i", normals, r.V[r.F[:, 0]]) > 0)


def test_remesh_of_given_points_and_its_errors(sphere):
    s = ccbn.sample(sphere.vertices, sphere.faces, 300, seed=2)
    r = ccbn.remesh(sphere.vertices, sphere.faces, points=s.points, weights=s.weights)
    assert r.V.shape == (300, 3) and r.report["output"]["triangles"] == 2 * 300 - 4
    assert r.report["cell_share_deviation"]["max_relative"] < 1e-6
    with pytest.raises(ValueError, match="n or points"):
        ccbn.remesh(sphere.vertices, sphere.faces, 10, points=s.points)
    with pytest.raises(ValueError, match="weights"):
        ccbn.remesh(sphere.vertices, sphere.faces, points=s.points, weights=np.zeros(3))
