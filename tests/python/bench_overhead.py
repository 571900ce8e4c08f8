#!/usr/bin/python3
"""Python overhead: ccbn.sample against `ccbn sample` on the same mesh, run
alternately in one script (medians of --runs). Not part of CI.

    PYTHONPATH=build/python bench_overhead.py --ccbn build/bin/ccbn --mesh assets/bunny00.off -n 10000
"""
import argparse
import os
import statistics
import subprocess
import tempfile
import time

import ccbn


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--ccbn", required=True)
    parser.add_argument("--mesh", required=True)
    parser.add_argument("-n", type=int, default=10000)
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    cli, python, python_report = [], [], []
    with tempfile.TemporaryDirectory() as work:
        out = os.path.join(work, "points.ply")
        for _ in range(args.runs):
            start = time.perf_counter()
            subprocess.run([args.ccbn, "sample", args.mesh, "-n", str(args.n), "-o", out, "--quiet"], check=True)
            cli.append(time.perf_counter() - start)
            start = time.perf_counter()
            mesh = ccbn.load_mesh(args.mesh)
            s = ccbn.sample(mesh.vertices, mesh.faces, args.n)
            python.append(time.perf_counter() - start)
            s.report  # the measures `ccbn sample` computes for its summary line
            python_report.append(time.perf_counter() - start)
    c, p, r = statistics.median(cli), statistics.median(python), statistics.median(python_report)
    print("ccbn sample (process, load, sample, measures, write): %s -> median %.3f s" % (["%.3f" % t for t in cli], c))
    print("ccbn.load_mesh + ccbn.sample:                         %s -> median %.3f s (%.3f of the command)" %
          (["%.3f" % t for t in python], p, p / c))
    print("... + Sample.report (the same measures):              %s -> median %.3f s (%.3f of the command)" %
          (["%.3f" % t for t in python_report], r, r / c))


if __name__ == "__main__":
    main()
