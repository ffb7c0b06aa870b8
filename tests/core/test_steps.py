"""core/steps.py: the stencil after every step, its log and contact sheet."""
import numpy as np

from core.steps import StepRecorder


def test_counts_and_histograms_follow_the_planes(tmp_path):
    a = np.zeros((4, 6), np.uint32)
    rec = StepRecorder(a)
    b = a.copy()
    b[1:3, 2:5] = 1
    rec.record("glEnd", "stencil on", b)
    c = b.copy()
    c[0, 0] = 7
    c[1, 2] = 0
    rec.record("glClear", "stencil off", c)
    assert [s.changed for s in rec.steps] == [6, 2]
    assert rec.steps[1].histogram == {0: 18, 1: 5, 7: 1}
    rec.write(str(tmp_path / "f.png"))
    lines = (tmp_path / "f_steps.txt").read_text().splitlines()
    assert lines[0].split("\t")[:4] == ["0", "glEnd", "stencil on", "changed=6"]
    assert lines[1].endswith("0:18 1:5 7:1")
    assert np.array_equal(np.load(tmp_path / "f_steps.npy"), np.stack([b, c]))
    assert (tmp_path / "f_steps.png").stat().st_size > 0


def test_restart_forgets_the_steps_of_an_earlier_frame():
    rec = StepRecorder(np.zeros((2, 2), np.uint32))
    rec.record("glEnd", "", np.ones((2, 2), np.uint32))
    rec.restart(np.ones((2, 2), np.uint32))
    rec.record("glEnd", "", np.ones((2, 2), np.uint32))
    assert len(rec.steps) == 1 and rec.steps[0].changed == 0
