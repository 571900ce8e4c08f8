#!/usr/bin/python3
"""Tells the viewer's slow frames that it drew slowly from those during which
the machine stood still. On a shared virtual machine the host can stop the
guest's CPUs, all at once (its CPU quota spent) or one of them (taken for
something else): a thread on a stopped CPU does not run, and a frame waiting
for it is late by the pause, whatever the program does. A system-wide profile
shows a pause as a stretch with no samples on that CPU (an idle CPU is
sampled too); this script finds those stretches and subtracts them from the
frames that span them. Not part of CI (it needs a long run and perf).

    perf record -a -k CLOCK_MONOTONIC -F 499 -o perf.data -- \\
        xvfb-run -a -s "-screen 0 1280x720x24" build/bin/ccbn-viewer MESH \\
        -n 1000000 --script S --frame-log frames.csv
    tests/frame_freezes.py --frame-log frames.csv --perf-data perf.data

--perf-times FILE reads `perf script -F cpu,time` output instead of running
perf. The load (frame -1) and the first frame, which copies the first
snapshot to the GPU, are left out, as the viewer's own figures leave them.
A pause of every CPU is a freeze; a pause of one while another ran, a stall.
"""
import argparse
import json
import re
import subprocess
import sys

SAMPLE = re.compile(r"\[(\d+)\]\s+(\d+\.\d+):")


def read_frames(path):
    """[(frame, start_s, ms)] from a --frame-log file."""
    frames = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or line.startswith("frame,"):
                continue
            frame, start, ms = line.strip().split(",")
            frames.append((int(frame), float(start), float(ms)))
    return frames


def read_sample_times(lines):
    """{cpu: sorted sample times}."""
    by_cpu = {}
    for line in lines:
        m = SAMPLE.search(line)
        if m:
            by_cpu.setdefault(int(m.group(1)), []).append(float(m.group(2)))
    for times in by_cpu.values():
        times.sort()
    return by_cpu


def perf_script_lines(perf_data):
    out = subprocess.run(["perf", "script", "-i", perf_data, "-F", "cpu,time"], check=True,
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    return out.stdout.splitlines()


def pauses_in(times, gap_s):
    """(start, end) of every stretch longer than gap_s with no sample in `times`."""
    return [(a, b) for a, b in zip(times, times[1:]) if b - a > gap_s]


def union(intervals):
    merged = []
    for a, b in sorted(intervals):
        if merged and a <= merged[-1][1]:
            merged[-1] = (merged[-1][0], max(merged[-1][1], b))
        else:
            merged.append((a, b))
    return merged


def overlaps(a, b):
    return a[0] < b[1] and b[0] < a[1]


def pauses(by_cpu, gap_s):
    """The freezes (every CPU at once), the stalls (one CPU, no freeze in
    them) and the union of both (the time some CPU stood still)."""
    every = sorted(t for times in by_cpu.values() for t in times)
    freezes = pauses_in(every, gap_s)
    any_cpu = union([p for times in by_cpu.values() for p in pauses_in(times, gap_s)])
    stalls = [p for p in any_cpu if not any(overlaps(p, f) for f in freezes)]
    return freezes, stalls, any_cpu


def frozen_seconds(start, end, freezes):
    """How much of [start, end) the machine stood still."""
    return sum(max(0.0, min(end, b) - max(start, a)) for a, b in freezes)


def longest(intervals):
    return 1e3 * max((b - a for a, b in intervals), default=0.0)


def analyse(frames, by_cpu, gap_ms, slow_ms):
    freezes, stalls, any_cpu = pauses(by_cpu, gap_ms / 1e3)
    first = max(times[0] for times in by_cpu.values())
    last = min(times[-1] for times in by_cpu.values())
    rows = []
    for frame, start, ms in frames:
        end = start + ms / 1e3
        if frame < 1 or start < first or end > last:  # the load, the first frame, or outside the profile
            continue
        frozen_ms = 1e3 * frozen_seconds(start, end, freezes)
        stalled_ms = 1e3 * frozen_seconds(start, end, any_cpu)
        rows.append({"frame": frame, "start_s": start, "ms": ms, "frozen_ms": frozen_ms, "stalled_ms": stalled_ms,
                     "in_a_stall": any(overlaps((start, end), p) for p in stalls),
                     "own_ms": ms - frozen_ms, "unstalled_ms": ms - stalled_ms})
    slow = [r for r in rows if r["ms"] > slow_ms]
    return {
        "frames": len(rows),
        "cpus": len(by_cpu),
        "freezes": len(freezes),
        "frozen_ms_total": 1e3 * sum(b - a for a, b in freezes),
        "longest_freeze_ms": longest(freezes),
        "stalls": len(stalls),
        "longest_stall_ms": longest(stalls),
        "slow_ms": slow_ms,
        "slow_frames": len(slow),
        "slow_frames_in_a_freeze": sum(1 for r in slow if r["frozen_ms"] > 0),
        "slow_frames_in_a_stall": sum(1 for r in slow if r["in_a_stall"]),
        "slow_frames_without_the_freezes": sum(1 for r in rows if r["own_ms"] > slow_ms),
        "slow_frames_without_the_stalls": sum(1 for r in rows if r["unstalled_ms"] > slow_ms),
        "longest_frame_ms": max((r["ms"] for r in rows), default=0.0),
        "longest_frame_without_the_freezes_ms": max((r["own_ms"] for r in rows), default=0.0),
        "longest_frame_without_the_stalls_ms": max((r["unstalled_ms"] for r in rows), default=0.0),
        "slowest": sorted(slow, key=lambda r: -r["ms"])[:10],
    }


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--frame-log", required=True, help="the viewer's --frame-log file")
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--perf-data", help="perf record -a -k CLOCK_MONOTONIC output")
    source.add_argument("--perf-times", help="perf script -F cpu,time output")
    parser.add_argument("--gap-ms", type=float, default=8.0, help="no sample for this long: a freeze")
    parser.add_argument("--slow-ms", type=float, default=50.0, help="a frame longer than this is slow")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    try:
        frames = read_frames(args.frame_log)
        if args.perf_times:
            with open(args.perf_times) as f:
                by_cpu = read_sample_times(f)
        else:
            by_cpu = read_sample_times(perf_script_lines(args.perf_data))
    except (OSError, ValueError, subprocess.CalledProcessError) as e:
        print("frame_freezes.py: %s" % e, file=sys.stderr)
        return 1
    if not by_cpu or min(len(times) for times in by_cpu.values()) < 2:
        print("frame_freezes.py: the profile has no samples (record with perf record -a)", file=sys.stderr)
        return 1
    result = analyse(frames, by_cpu, args.gap_ms, args.slow_ms)
    if args.json:
        print(json.dumps(result, indent=1))
        return 0
    print("%d frames in the profile (%d CPUs); pauses over %.0f ms: %d freezes of every CPU (%.1f ms in all, "
          "the longest %.1f ms), %d stalls of one (the longest %.1f ms)" %
          (result["frames"], result["cpus"], args.gap_ms, result["freezes"], result["frozen_ms_total"],
           result["longest_freeze_ms"], result["stalls"], result["longest_stall_ms"]))
    print("frames over %.0f ms: %d, of which %d span a freeze and %d a stall; without the freezes: %d, "
          "without the stalls too: %d" %
          (args.slow_ms, result["slow_frames"], result["slow_frames_in_a_freeze"], result["slow_frames_in_a_stall"],
           result["slow_frames_without_the_freezes"], result["slow_frames_without_the_stalls"]))
    print("longest frame %.1f ms; without the freezes %.1f ms, without the stalls too %.1f ms" %
          (result["longest_frame_ms"], result["longest_frame_without_the_freezes_ms"],
           result["longest_frame_without_the_stalls_ms"]))
    for r in result["slowest"]:
        print("  frame %d at %.3f s: %.1f ms, %.1f ms of it frozen, %.1f ms stalled" %
              (r["frame"], r["start_s"], r["ms"], r["frozen_ms"], r["stalled_ms"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
