"""frame_freezes.py on a made-up profile and frame log whose pauses and frame
lengths are known here: two CPUs sampled every millisecond each (out of
step) for a second, with one 35 ms stretch where neither has a sample (a
freeze) and one 100 ms stretch where only CPU 1 has none (a stall)."""
import importlib.util
import os

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location("frame_freezes", os.path.join(HERE, "frame_freezes.py"))
frame_freezes = importlib.util.module_from_spec(spec)
spec.loader.exec_module(frame_freezes)

FREEZE = (100.300, 100.335)
STALL = (100.500, 100.600)  # CPU 1 only


def perf_times():
    lines = []
    for i in range(2000):
        t, cpu = 100.0 + 0.0005 * i, i % 2
        if FREEZE[0] < t < FREEZE[1] or (cpu == 1 and STALL[0] < t < STALL[1]):
            continue
        lines.append("[%03d] %.6f:" % (cpu, t))
    return lines


FRAME_MS = [10.0] * 20 + [60.0, 80.0] + [10.0] * 15 + [120.0] + [10.0] * 30


def frame_log(path):
    # The load, then frames of 10 ms; a 60 ms one in no pause (frame 20), an
    # 80 ms one over the freeze (21), a 120 ms one over the stall (37).
    rows, start = [(-1, 95.0, 5000.0)], 100.0
    for frame, ms in enumerate(FRAME_MS):
        rows.append((frame, start, ms))
        start += ms / 1e3
    with open(path, "w") as f:
        f.write("# ccbn-viewer frames\nframe,start_s,ms\n")
        for r in rows:
            f.write("%d,%.6f,%.3f\n" % r)


def test_slow_frames_over_a_freeze_or_a_stall_are_told_from_one_drawn_slowly(tmp_path):
    log = tmp_path / "frames.csv"
    frame_log(log)
    by_cpu = frame_freezes.read_sample_times(perf_times())
    assert sorted(by_cpu) == [0, 1]
    result = frame_freezes.analyse(frame_freezes.read_frames(log), by_cpu, gap_ms=8, slow_ms=50)
    assert result["freezes"] == 1 and result["stalls"] == 1
    assert result["longest_freeze_ms"] == pytest.approx(35.0, abs=1.5)
    assert result["longest_stall_ms"] == pytest.approx(100.0, abs=1.5)
    assert result["frames"] == len(FRAME_MS) - 1  # the load and frame 0 left out
    assert result["slow_frames"] == 3
    assert result["slow_frames_in_a_freeze"] == 1
    assert result["slow_frames_in_a_stall"] == 1
    assert result["slow_frames_without_the_freezes"] == 2
    assert result["slow_frames_without_the_stalls"] == 1
    assert result["longest_frame_ms"] == pytest.approx(120.0)
    assert result["longest_frame_without_the_freezes_ms"] == pytest.approx(120.0)
    assert result["longest_frame_without_the_stalls_ms"] == pytest.approx(60.0)
    by_frame = {r["frame"]: r for r in result["slowest"]}
    assert by_frame[20]["stalled_ms"] == 0
    assert by_frame[21]["own_ms"] == pytest.approx(80.0 - 35.0, abs=1.5)
    assert by_frame[37]["frozen_ms"] == 0
    assert by_frame[37]["unstalled_ms"] == pytest.approx(120.0 - 100.0, abs=1.5)


def test_the_command_line_reads_perf_script_output(tmp_path, capsys):
    log, times = tmp_path / "frames.csv", tmp_path / "times.txt"
    frame_log(log)
    times.write_text("\n".join(perf_times()) + "\n")
    assert frame_freezes.main(["--frame-log", str(log), "--perf-times", str(times)]) == 0
    out = capsys.readouterr().out
    assert "frames over 50 ms: 3, of which 1 span a freeze and 1 a stall; without the freezes: 2, " \
           "without the stalls too: 1" in out


def test_an_empty_profile_is_an_error(tmp_path, capsys):
    log, times = tmp_path / "frames.csv", tmp_path / "times.txt"
    frame_log(log)
    times.write_text("")
    assert frame_freezes.main(["--frame-log", str(log), "--perf-times", str(times)]) == 1
    assert "no samples" in capsys.readouterr().err
