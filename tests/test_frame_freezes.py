"""frame_freezes.py on a made-up profile and frame log, whose freezes and
frame lengths are known here: two CPUs sampled every 0.5 ms for a second,
with one 35 ms stretch where neither has a sample."""
import importlib.util
import os

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location("frame_freezes", os.path.join(HERE, "frame_freezes.py"))
frame_freezes = importlib.util.module_from_spec(spec)
spec.loader.exec_module(frame_freezes)

FREEZE = (100.3000, 100.3350)


def perf_times():
    lines = []
    for i in range(2000):
        t = 100.0 + 0.0005 * i
        if FREEZE[0] < t < FREEZE[1]:
            continue
        lines.append("[%03d] %.6f:" % (i % 2, t))
    return lines


def frame_log(path):
    # The load, then frames of 10 ms, a 60 ms one with no freeze in it, an
    # 80 ms one that spans the whole freeze, and 10 ms ones again.
    rows, start, frame = [(-1, 95.0, 5000.0)], 100.0, 0
    for ms in [10.0] * 20 + [60.0, 80.0] + [10.0] * 50:
        rows.append((frame, start, ms))
        start += ms / 1e3
        frame += 1
    with open(path, "w") as f:
        f.write("# ccbn-viewer frames\nframe,start_s,ms\n")
        for r in rows:
            f.write("%d,%.6f,%.3f\n" % r)


def test_a_slow_frame_that_spans_a_freeze_is_told_from_one_drawn_slowly(tmp_path):
    log = tmp_path / "frames.csv"
    frame_log(log)
    times, cpus = frame_freezes.read_sample_times(perf_times())
    assert cpus == 2
    result = frame_freezes.analyse(frame_freezes.read_frames(log), times, gap_ms=8, slow_ms=50)
    assert result["freezes"] == 1
    assert result["longest_freeze_ms"] == pytest.approx(35.0, abs=1.0)
    assert result["frames"] == 71  # the load and frame 0 left out; the last frames end past the profile
    assert result["slow_frames"] == 2
    assert result["slow_frames_in_a_freeze"] == 1
    assert result["slow_frames_without_the_freezes"] == 1
    assert result["longest_frame_ms"] == pytest.approx(80.0)
    assert result["longest_frame_without_the_freezes_ms"] == pytest.approx(60.0)
    by_frame = {r["frame"]: r for r in result["slowest"]}
    assert by_frame[21]["own_ms"] == pytest.approx(80.0 - 35.0, abs=1.0)
    assert by_frame[20]["frozen_ms"] == 0


def test_the_command_line_reads_perf_script_output(tmp_path, capsys):
    log, times = tmp_path / "frames.csv", tmp_path / "times.txt"
    frame_log(log)
    times.write_text("\n".join(perf_times()) + "\n")
    assert frame_freezes.main(["--frame-log", str(log), "--perf-times", str(times)]) == 0
    out = capsys.readouterr().out
    assert "frames over 50 ms: 2, of which 1 span a freeze; without the freezes: 1" in out


def test_an_empty_profile_is_an_error(tmp_path, capsys):
    log, times = tmp_path / "frames.csv", tmp_path / "times.txt"
    frame_log(log)
    times.write_text("")
    assert frame_freezes.main(["--frame-log", str(log), "--perf-times", str(times)]) == 1
    assert "no samples" in capsys.readouterr().err
