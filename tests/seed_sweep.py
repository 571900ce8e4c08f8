#!/usr/bin/python3
"""Runs `ccbn sample` over many meshes, point counts and seeds, as a new user
would, and reports every run that did not converge, failed or crashed.
Not part of CI (it takes tens of minutes); run it after changing the optimizer.

    seed_sweep.py --ccbn build/bin/ccbn [--meshes DIR ...] [-n 2000 5000]
                  [--seeds 1 2 3 4 5] [--jobs 2] [--work /tmp/ccbn-sweep]

Meshes: every .off/.obj/.ply/.stl in the folders given, by default
../shared/meshes and the hard cases of hard_meshes.py (generated into the
work folder). Exit status 1 if any run ended without output.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def run_one(ccbn, mesh, n, seed, work, timeout, extra):
    name = "%s_n%d_s%d" % (os.path.splitext(os.path.basename(mesh))[0], n, seed)
    points, report = os.path.join(work, name + ".ply"), os.path.join(work, name + ".json")
    for path in (points, report):
        if os.path.exists(path):
            os.remove(path)
    command = [ccbn, "sample", mesh, "-n", str(n), "--seed", str(seed), "--threads", "1", "-o", points,
               "--report", report, "--quiet"] + extra
    start = time.time()
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
        code, message = done.returncode, done.stderr.strip().splitlines()
    except subprocess.TimeoutExpired:
        code, message = "timeout", ["no end after %d s" % timeout]
    seconds = time.time() - start
    result = {"mesh": os.path.basename(mesh), "n": n, "seed": seed, "code": code, "seconds": seconds,
              "message": message[-1] if message else "", "output": os.path.exists(points)}
    if os.path.exists(report):
        with open(report) as f:
            r = json.load(f)
        result["std"] = r.get("capacity_rel_std")
        result["max_err"] = r.get("capacity_max_rel_err")
        result["recoveries"] = r.get("recoveries", {})
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--ccbn", default=os.path.join(HERE, "..", "build", "bin", "ccbn"))
    parser.add_argument("--meshes", nargs="*")
    parser.add_argument("-n", nargs="*", type=int, default=[2000, 5000])
    parser.add_argument("--seeds", nargs="*", type=int, default=[1, 2, 3, 4, 5])
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--timeout", type=int, default=900)
    parser.add_argument("--work", default="/tmp/ccbn-sweep")
    parser.add_argument("--extra", nargs=argparse.REMAINDER, default=[], help="more ccbn sample options")
    args = parser.parse_args()

    os.makedirs(args.work, exist_ok=True)
    folders = args.meshes
    if folders is None:
        hard = os.path.join(args.work, "hard_meshes")
        subprocess.run([sys.executable, os.path.join(HERE, "hard_meshes.py"), hard], check=True, capture_output=True)
        folders = [os.path.join(HERE, "..", "..", "shared", "meshes"), hard]
    meshes = sorted(os.path.join(d, f) for d in folders if os.path.isdir(d) for f in os.listdir(d)
                    if f.rsplit(".", 1)[-1].lower() in ("off", "obj", "ply", "stl"))
    runs = [(m, n, s) for m in meshes for n in args.n for s in args.seeds]
    print("%d runs: %d meshes x n %s x seeds %s" % (len(runs), len(meshes), args.n, args.seeds), flush=True)

    results = []
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        futures = [pool.submit(run_one, args.ccbn, m, n, s, args.work, args.timeout, args.extra) for m, n, s in runs]
        for future in concurrent.futures.as_completed(futures):
            r = future.result()
            results.append(r)
            flag = "" if r["code"] == 0 else "  <-- exit %s: %s" % (r["code"], r["message"])
            print("%-28s n %5d seed %d  %6.1f s  std %-9s%s" % (r["mesh"], r["n"], r["seed"], r["seconds"],
                                                              "%.2e" % r["std"] if r.get("std") is not None else "-",
                                                              flag), flush=True)

    results.sort(key=lambda r: (r["mesh"], r["n"], r["seed"]))
    print("\n| mesh | runs | converged (exit 0) | stopped short (exit 2) | no output | worst std | median s |")
    print("|---|---|---|---|---|---|---|")
    for mesh in sorted(set(r["mesh"] for r in results)):
        rs = [r for r in results if r["mesh"] == mesh]
        stds = [r["std"] for r in rs if r.get("std") is not None]
        seconds = sorted(r["seconds"] for r in rs)
        print("| %s | %d | %d | %d | %d | %s | %.1f |" % (
            mesh, len(rs), sum(r["code"] == 0 for r in rs), sum(r["code"] == 2 for r in rs),
            sum(not r["output"] for r in rs), "%.1e" % max(stds) if stds else "-", seconds[len(seconds) // 2]))
    bad = [r for r in results if r["code"] != 0]
    print("\n%d of %d runs converged; %d stopped short with output; %d ended without output." % (
        len(results) - len(bad), len(results), sum(r["code"] == 2 for r in results),
        sum(not r["output"] for r in results)))
    for r in bad:
        print("  %s n=%d seed=%d: exit %s, %s" % (r["mesh"], r["n"], r["seed"], r["code"], r["message"]))
    return 1 if any(not r["output"] for r in results) else 0


if __name__ == "__main__":
    sys.exit(main())
