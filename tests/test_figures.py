"""The simulation's figures and the build cache that keeps `simulate` fast."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import EXAMPLE
from PIL import Image

from mrmgen.config import load
from mrmgen.runtime.ccontroller import build_c_controller, cached_c_controller, controller_translation_unit
from mrmgen.runtime.simulation.figure_cache import figure_names
from mrmgen.runtime.simulation.metrics import metrics
from mrmgen.runtime.simulation.plots import write_figures
from mrmgen.runtime.simulation.simulate import run
from mrmgen.runtime.testdata.chains import random_chain


def test_translation_unit_inlines_each_local_header_once():
    files = {
        "a.h": "#ifndef A\n#define A\nint a;\n#endif",
        "b.h": '#include "a.h"\nint b;',
        "m.c": '#include "a.h"\n#include <math.h>\nint m;',
        "c.c": '#include "b.h"\n#include "a.h"\nint c;',
    }
    text = controller_translation_unit(files, ("m.c", "c.c"))
    assert text.count("int a;") == 1 and text.count("#include <math.h>") == 1
    assert text.index("int a;") < text.index("int m;") < text.index("int b;") < text.index("int c;")
    assert '#include "' not in text


@pytest.mark.parametrize("precision", ["double", "float"])
def test_cached_controller_steps_as_the_folder_build_and_is_built_once(precision):
    chain = load(EXAMPLE)
    q0 = np.array(chain.simulation.initial_position)
    cached, again = cached_c_controller(chain, q0, precision), cached_c_controller(chain, q0, precision)
    assert cached.lib._name == again.lib._name  # the same library file: compiled once
    built = build_c_controller(chain, q0, precision=precision)
    rng = np.random.default_rng(3)
    for _ in range(300):
        q, qd = q0 + 0.2 * rng.standard_normal(2), 0.3 * rng.standard_normal(2)
        tau_c, force = 0.01 * rng.standard_normal(2), 3.0 * rng.standard_normal(3)
        a, b = cached.step(q, qd, tau_c, force), built.step(q, qd, tau_c, force)
        assert a[1] == b[1] and np.array_equal(a[0], b[0])


@pytest.mark.slow
@pytest.mark.parametrize("joints", [2, 7])
def test_figures_are_numbered_sized_for_their_joints_and_show_the_verdict(tmp_path, joints):
    chain = load(EXAMPLE) if joints == 2 else random_chain(7, 0)
    tr = run(chain, controller="c", duration=2.0)
    m = metrics(tr)
    names = write_figures(tr, tmp_path, m)
    again = write_figures(tr, tmp_path / "again", m)
    assert again == names and all((tmp_path / n).read_bytes() == (tmp_path / "again" / n).read_bytes() for n in names)
    assert [int(n[3 : n.index("_")]) for n in names] == list(range(1, 11))  # Fig. 1 .. Fig. 10
    assert names == figure_names(tr)  # listed in metrics.json before they are drawn
    for name in names:
        width, height = Image.open(tmp_path / name).size
        assert width <= 800 and height <= 1100, (name, width, height)  # readable at 7 joints too
    small = Image.open(tmp_path / "fig3_tracking_errors.png").size[1]
    assert (small > 800) == (joints == 7)  # one panel per joint
    verdict = np.asarray(Image.open(tmp_path / "fig10_verdict.png").convert("RGB"), int)
    green, red = (verdict == [44, 160, 44]).all(axis=2).sum(), (verdict == [214, 39, 40]).all(axis=2).sum()
    failed = sum(not c["passed"] for c in m["acceptance"]["criteria"].values())
    assert (green > 2000) == (failed < len(m["acceptance"]["criteria"]))  # a green bar per criterion met
    assert (red > 2000) == (failed > 0)  # a red bar per criterion missed (the dashed threshold is thin)


def test_a_faulted_step_adds_the_status_figure(tmp_path):
    """Fig. 11 (status codes over time) is drawn only when some step was not OK."""
    chain = load(EXAMPLE)
    tr = run(chain, controller="c", duration=0.2)
    assert not tr.status.any() and "fig11_status_codes.png" not in figure_names(tr)
    tr.status[50] = 4
    m = metrics(tr)
    names = write_figures(tr, tmp_path, m)
    assert names == figure_names(tr) and names[-1] == "fig11_status_codes.png"


def _long_verdict_metrics() -> dict:
    """A verdict of five failures (the unstable variant of the example's, 600 characters), judged
    beyond the floor: the longest text and the fullest legend Fig. 10 draws."""
    crit = {
        name: {"metric": metric, "value": 1.5, "threshold": 1.0, "relation": "<", "passed": False}
        for name, metric in (
            ("intention", "intention_error_ratio"),
            ("force", "force_ratio_end"),
            ("saturation", "torque_saturation_fraction"),
            ("torque", "torque_need_ratio"),
            ("status", "status_errors"),
        )
    }
    crit["intention"].update(raw_value=1.9, floor=0.4, measured_against="kinematic_floor", can_fail=True)
    words = "intention error beyond the kinematic floor 5.41 of the motion, must be < 0.1, from t = 3.97 s; "
    return {"acceptance": {"criteria": crit, "verdict": "not accepted: " + words * 6}}


def test_the_verdict_figure_keeps_its_text_inside_and_its_legend_off_the_bars():
    """The verdict's lines were cut at the figure's edge once, and the floor's legend sat on the
    status row's bar; every text now lies inside the figure and the legend above the bars."""
    from mrmgen.runtime.simulation.plots import verdict_figure

    fig = verdict_figure(_long_verdict_metrics())
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    box = fig.bbox
    (a,) = fig.axes
    texts = [t for t in [*fig.texts, *a.texts] if t.get_text()]
    assert len(texts) >= 7  # the title, the verdict, a value per criterion
    for t in texts:
        e = t.get_window_extent(r)
        assert box.x0 <= e.x0 and e.x1 <= box.x1 and box.y0 <= e.y0 and e.y1 <= box.y1, t.get_text()[:40]
    legend = a.get_legend().get_window_extent(r)
    bars = a.get_window_extent(r)
    assert legend.y0 >= bars.y1 - 1  # above the axes, not over a bar
    (said,) = [t for t in fig.texts if t.get_text().startswith("not accepted")]
    assert said.get_window_extent(r).y0 >= legend.y1 - 1 and said.get_text().count("\n") >= 4  # wrapped, on top
