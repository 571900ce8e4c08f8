#!/usr/bin/python3
"""Tells the viewer's slow frames that it drew slowly from those during which
the whole machine stood still. On a shared virtual machine the host can stop
every CPU of the guest at once (its CPU quota spent): nothing runs, and any
frame in progress is late by the pause, whatever the program does. A
system-wide profile shows such a pause as a stretch with no samples on any
CPU; this script finds those stretches and subtracts them from the frames
that span them. Not part of CI (it needs a long run and perf).

    perf record -a -k CLOCK_MONOTONIC -F 999 -o perf.data -- \\
        xvfb-run -a -s "-screen 0 1280x720x24" build/bin/ccbn-viewer MESH \\
        -n 1000000 --script S --frame-log frames.csv
    tests/frame_freezes.py --frame-log frames.csv --perf-data perf.data

--perf-times FILE reads `perf script -F cpu,time` output instead of running
perf. The load (frame -1) and the first frame, which copies the first
snapshot to the GPU, are left out, as the viewer's own figures leave them.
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
    """Sorted sample times of every CPU, and the number of CPUs seen."""
    times, cpus = [], set()
    for line in lines:
        m = SAMPLE.search(line)
        if m:
            cpus.add(m.group(1))
            times.append(float(m.group(2)))
    times.sort()
    return times, len(cpus)


def perf_script_lines(perf_data):
    out = subprocess.run(["perf", "script", "-i", perf_data, "-F", "cpu,time"], check=True,
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    return out.stdout.splitlines()


def freezes_in(times, gap_s):
    """(start, end) of every stretch longer than gap_s with no sample at all."""
    return [(a, b) for a, b in zip(times, times[1:]) if b - a > gap_s]


def frozen_seconds(start, end, freezes):
    """How much of [start, end) the machine stood still."""
    return sum(max(0.0, min(end, b) - max(start, a)) for a, b in freezes)


def analyse(frames, times, gap_ms, slow_ms):
    freezes = freezes_in(times, gap_ms / 1e3)
    first, last = times[0], times[-1]
    rows = []
    for frame, start, ms in frames:
        end = start + ms / 1e3
        if frame < 1 or start < first or end > last:  # the load, the first frame, or outside the profile
            continue
        frozen_ms = 1e3 * frozen_seconds(start, end, freezes)
        rows.append({"frame": frame, "start_s": start, "ms": ms, "frozen_ms": frozen_ms, "own_ms": ms - frozen_ms})
    slow = [r for r in rows if r["ms"] > slow_ms]
    return {
        "frames": len(rows),
        "freezes": len(freezes),
        "frozen_ms_total": 1e3 * sum(b - a for a, b in freezes),
        "longest_freeze_ms": 1e3 * max((b - a for a, b in freezes), default=0.0),
        "slow_ms": slow_ms,
        "slow_frames": len(slow),
        "slow_frames_in_a_freeze": sum(1 for r in slow if r["frozen_ms"] > 0),
        "slow_frames_without_the_freezes": sum(1 for r in rows if r["own_ms"] > slow_ms),
        "longest_frame_ms": max((r["ms"] for r in rows), default=0.0),
        "longest_frame_without_the_freezes_ms": max((r["own_ms"] for r in rows), default=0.0),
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
                times, cpus = read_sample_times(f)
        else:
            times, cpus = read_sample_times(perf_script_lines(args.perf_data))
    except (OSError, ValueError, subprocess.CalledProcessError) as e:
        print("frame_freezes.py: %s" % e, file=sys.stderr)
        return 1
    if len(times) < 2:
        print("frame_freezes.py: the profile has no samples (record with perf record -a)", file=sys.stderr)
        return 1
    result = analyse(frames, times, args.gap_ms, args.slow_ms)
    result["cpus"] = cpus
    if args.json:
        print(json.dumps(result, indent=1))
        return 0
    print("%d frames in the profile (%d CPUs); %d freezes of the whole machine over %.0f ms, %.1f ms in all, "
          "the longest %.1f ms" % (result["frames"], cpus, result["freezes"], args.gap_ms, result["frozen_ms_total"],
                                   result["longest_freeze_ms"]))
    print("frames over %.0f ms: %d, of which %d span a freeze; without the freezes: %d" %
          (args.slow_ms, result["slow_frames"], result["slow_frames_in_a_freeze"],
           result["slow_frames_without_the_freezes"]))
    print("longest frame %.1f ms; without the freezes %.1f ms" %
          (result["longest_frame_ms"], result["longest_frame_without_the_freezes_ms"]))
    for r in result["slowest"]:
        print("  frame %d at %.3f s: %.1f ms, %.1f ms of it frozen" % (r["frame"], r["start_s"], r["ms"], r["frozen_ms"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
