"""Tests of the slider explorers (stsbook.explorers).

Static explorers: the slider must be jslinked to the frame stack (so the embedded HTML
switches frames without a kernel), every frame a distinct PNG. Live explorers: moving a
slider must recompute, and the displayed Floquet numbers must match an independent
full-period integration of the roll equation with scipy. Every explorer (discovered from the
package): its redraw time printed as a benchmark figure, its displayed numbers against the CLI's
JSON for the same parameters.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

ipywidgets = pytest.importorskip("ipywidgets")

from stsbook.explorers import base  # noqa: E402
from stsbook.explorers import roll as widgets  # noqa: E402
from stsbook.figures.geometry_figs import fig_mode_shape  # noqa: E402


def _direct_trace(omega, mu, amp):
    c = 6 * amp / (math.pi * (3 * mu + 1)) * omega
    rhs = lambda t, y: [y[1], -(4 - c * math.sin(omega * t)) * y[0],
                        y[3], -(4 - c * math.sin(omega * t)) * y[2]]
    y = solve_ivp(rhs, (0, 2 * math.pi / omega), [1, 0, 0, 1], method="DOP853",
                  rtol=1e-12, atol=1e-14).y[:, -1]
    return y[0] + y[3]


def _embedded_state(box):
    """The widget state the HTML embedder gets (all live widgets, as nbclient stores them)."""
    from ipywidgets.embed import embed_data

    return embed_data(views=[box])["manager_state"]["state"]


def _links_of(box):
    """Embedded LinkModels that tie the box's slider to its stack, as (source, target) pairs."""
    found = []
    for model in _embedded_state(box).values():
        if model["model_name"] == "LinkModel":
            src, tgt = model["state"]["source"], model["state"]["target"]
            ends = {src[0].replace("IPY_MODEL_", ""), tgt[0].replace("IPY_MODEL_", "")}
            if ends == {box.slider.model_id, box.stack.model_id}:
                found.append((src[1], tgt[1]))
    return found


@pytest.mark.slow
def test_frame_explorer_structure_and_link():
    box = base.frame_explorer(lambda p: fig_mode_shape(phases=p), [2, 3, 5], "phases", dpi=30)
    assert isinstance(box.slider, ipywidgets.SelectionSlider)
    assert isinstance(box.stack, ipywidgets.Stack)
    assert list(box.slider.options) == ["2", "3", "5"]
    assert len(box.stack.children) == 3 and len(set(box.frames)) == 3
    assert all(f[:4] == b"\x89PNG" for f in box.frames)
    links = _links_of(box)
    assert len(links) == 1
    assert set(links[0]) == {"index", "selected_index"}
    assert "stsbook-frame-explorer" in box._dom_classes
    assert "stsbook-frame-2" in box.stack.children[2]._dom_classes


def test_outside_the_book_build_explorers_render_no_phone_frames(monkeypatch):
    """Jupyter, Voila and nbval: one frame set, the wide one; nothing is drawn for phones."""
    from stsbook.figures.web import PHONE_ENV

    monkeypatch.delenv(PHONE_ENV)
    box = base.frame_explorer(lambda p: fig_mode_shape(phases=p), [2, 3], "phases", dpi=30)
    grid = base.frame_grid_explorer(lambda p, q: fig_mode_shape(phases=p + q), [1, 2], [1, 2], ("p", "q"), dpi=30)
    assert box.phone_frames == [] and len(box.children) == 2 and len(box.frames) == 2
    assert grid.phone_frames == [] and len(grid.children) == 3 and len(grid.frames) == 4


@pytest.mark.slow
def test_frame_explorer_phone_frames_are_stacked_and_read_on_a_phone():
    """The phone frame set: a second stack on the same slider, hidden in Jupyter, whose frames
    show their smallest text >= 10 px in a phone's 342-px column (issue 15) and are taller than
    wide where the wide frames are wider than tall (Fig. 1's three panels stacked)."""
    import io

    from PIL import Image

    from stsbook.figures import web
    from stsbook.figures.style import PHONE_COLUMN_PX

    from stsbook.figures.geometry_figs import fig1_geometry

    box = base.frame_explorer(lambda t: fig1_geometry(theta_deg=t), [20, 30], "theta", initial=30, dpi=30)
    phone = box.children[2]
    assert isinstance(phone, ipywidgets.Stack) and "stsbook-phone-frames" in phone._dom_classes
    assert "stsbook-wide-frames" in box.stack._dom_classes
    assert phone.layout.display == "none" and phone.selected_index == 1
    linked = [m for m in _embedded_state(box).values() if m["model_name"] == "LinkModel"
              and {e[0].replace("IPY_MODEL_", "") for e in (m["state"]["source"], m["state"]["target"])}
              == {box.slider.model_id, phone.model_id}]
    assert len(linked) == 1
    assert len(box.phone_frames) == 2 and len(set(box.phone_frames)) == 2
    for wide, png in zip(box.frames, box.phone_frames):
        with Image.open(io.BytesIO(png)) as im, Image.open(io.BytesIO(wide)) as wi:
            assert im.width <= 2 * PHONE_COLUMN_PX + 2 and im.height > im.width
            assert wi.width > wi.height
            # the frame fills the phone's column (width 100%)
            assert float(web.text_record(png)) * PHONE_COLUMN_PX / im.width >= 10.0
    assert len(base.frame_explorer(lambda p: fig_mode_shape(phases=p), [2, 3], "p", dpi=30,
                                   phone=None).children) == 2


def test_wide_frames_read_at_11_px_in_the_column():
    """A frame fills the book's column (width 100%, 688 px at 1280): a figure drawn with 5-pt text
    and 4.5-pt ticks still shows its smallest text at >= 11 px there (render_frames fits it)."""
    import io

    from matplotlib.figure import Figure
    from PIL import Image

    from stsbook.figures import web

    def render(k):
        fig = Figure(figsize=(8.0, 3.0), layout="constrained")
        ax = fig.add_subplot()
        ax.plot([0, 1], [0, k])
        ax.set_title(f"k = {k}", fontsize=5)
        ax.tick_params(labelsize=4.5)
        return fig

    frames, phone = base.render_frames(render, [1, 2], phone=None)
    assert phone == []
    for png in frames:
        with Image.open(io.BytesIO(png)) as im:
            assert float(web.text_record(png)) * base.COLUMN_PX / im.width >= 11.0


@pytest.mark.slow
def test_frame_grid_explorer_nests_stacks_under_two_sliders():
    """Two sliders over a grid: an outer Stack (one inner Stack per outer value) per frame set,
    the outer slider linked to both outer stacks, the inner slider to every inner stack; the
    phone set is hidden in Jupyter and its frames read on a phone (>= 10 px in 342 px)."""
    import io

    from PIL import Image

    from stsbook.figures import web
    from stsbook.figures.style import PHONE_COLUMN_PX

    from stsbook.figures.geometry_figs import fig1_geometry

    box = base.frame_grid_explorer(lambda t, p: fig1_geometry(theta_deg=t + p), [20, 30], [0, 2, 4],
                                   ("theta", "extra"), labels=(None, lambda v: f"+{v}"), dpi=30)
    outer_slider, inner_slider, wide, phone = box.children
    assert box.sliders == (outer_slider, inner_slider) and box.stack is wide
    assert list(outer_slider.options) == ["20", "30"] and list(inner_slider.options) == ["+0", "+2", "+4"]
    assert "stsbook-wide-frames" in wide._dom_classes and "stsbook-phone-frames" in phone._dom_classes
    assert phone.layout.display == "none" and wide.layout.display is None
    assert box.values == [(20, 0), (20, 2), (20, 4), (30, 0), (30, 2), (30, 4)]
    assert len(set(box.frames)) == 6 and len(set(box.phone_frames)) == 6
    for frame_set, pngs in ((wide, box.frames), (phone, box.phone_frames)):
        assert [len(inner.children) for inner in frame_set.children] == [3, 3]
        for i, inner in enumerate(frame_set.children):
            assert not any(c.startswith("stsbook-") and c.endswith("-frames") for c in inner._dom_classes)
            for j, img in enumerate(inner.children):
                assert img.value == pngs[3 * i + j]
                assert f"stsbook-frame-{3 * i + j}" in img._dom_classes
    def ref(widget):
        return f"IPY_MODEL_{widget.model_id}"

    links = {frozenset((m["state"]["source"][0], m["state"]["target"][0]))
             for m in _embedded_state(box).values() if m["model_name"] == "LinkModel"
             and {m["state"]["source"][0], m["state"]["target"][0]} & {ref(outer_slider), ref(inner_slider)}}

    want = {frozenset((ref(outer_slider), ref(s))) for s in (wide, phone)}
    want |= {frozenset((ref(inner_slider), ref(inner))) for s in (wide, phone) for inner in s.children}
    assert links == want
    for wide_png, png in zip(box.frames, box.phone_frames):
        with Image.open(io.BytesIO(png)) as im, Image.open(io.BytesIO(wide_png)) as wi:
            assert im.width <= 2 * PHONE_COLUMN_PX + 2 and im.height > im.width
            assert wi.width >= 2 * base.COLUMN_PX - 1  # two image pixels per CSS pixel of the column
            assert float(web.text_record(png)) * PHONE_COLUMN_PX / im.width >= 10.0
            assert float(web.text_record(wide_png)) * base.COLUMN_PX / wi.width >= 11.0
    with pytest.raises(ValueError, match="inner must hold at least 2"):
        base.frame_grid_explorer(lambda t, p: fig1_geometry(theta_deg=t), [20, 30], [0], ("a", "b"))
    with pytest.raises(ValueError, match="outer must be distinct|readouts of outer"):
        base.frame_grid_explorer(lambda t, p: fig1_geometry(theta_deg=t), [20, 30], [0, 1], ("a", "b"),
                                 labels=(lambda v: "x", None))


def test_frame_explorer_initial_and_errors():
    box = base.frame_explorer(lambda p: fig_mode_shape(phases=p), [2, 4], "p", initial=4, dpi=30)
    assert box.slider.index == 1 and box.stack.selected_index == 1
    with pytest.raises(ValueError, match="at least 2"):
        base.frame_explorer(lambda p: fig_mode_shape(phases=p), [2], "p")
    with pytest.raises(ValueError, match="distinct"):
        base.frame_explorer(lambda p: fig_mode_shape(phases=p), [2, 3], "p", label=lambda v: "x")


def test_frame_explorer_state_is_embeddable():
    # The embedded state must carry the images and the link, which is what the static HTML uses.
    box = base.frame_explorer(lambda p: fig_mode_shape(phases=p), [2, 3], "p", dpi=30)
    state = _embedded_state(box)
    names = {v["model_name"] for v in state.values()}
    assert {"SelectionSliderModel", "StackModel", "ImageModel", "LinkModel"} <= names
    stack = state[box.stack.model_id]["state"]
    assert stack["selected_index"] == 0 and len(stack["children"]) == 2


def test_roll_explorer_numbers_follow_sliders():
    ex = widgets.RollExplorer(omega=4.0, mass_ratio=0.01, amplitude_ratio=0.01, orbits=2.0, n=40)
    first = ex.image.value
    n1 = ex.numbers()
    assert n1["trace"] == pytest.approx(_direct_trace(4.0, 0.01, 0.01), abs=1e-9)
    assert n1["stable"] is False and n1["trace"] < -2
    ex.omega_slider.value = 3.0                       # between tongues: stable
    n2 = ex.numbers()
    assert n2["omega"] == 3.0 and n2["stable"] is True and n2["e_folding_orbits"] is None
    assert n2["trace"] == pytest.approx(_direct_trace(3.0, 0.01, 0.01), abs=1e-9)
    assert ex.image.value != first
    ex.mass_ratio.value = 2.0
    ex.amplitude_ratio.value = 0.2
    ex.omega.value = 2.0
    n3 = ex.numbers()
    assert n3["mass_ratio"] == pytest.approx(2.0) and n3["amplitude_ratio"] == pytest.approx(0.2)
    assert n3["trace"] == pytest.approx(_direct_trace(2.0, 2.0, 0.2), abs=1e-9)
    assert 'data-key="trace"' in ex.table.value
    assert math.isfinite(ex.last_update_seconds)


def test_roll_explorer_keys_match_cli_contract():
    keys = set(widgets.roll_numbers(4.0, 2.0, 0.01))
    assert {"omega", "mass_ratio", "amplitude_ratio", "mathieu_a", "mathieu_q", "trace",
            "multipliers", "exponent_per_radian", "e_folding_orbits", "stable"} <= keys


def test_roll_explorer_bad_window_reports_not_raises():
    ex = widgets.RollExplorer(omega=0.6, orbits=1.0, n=20)
    ex.window.value = 10 ** 0.5                        # window reaching Omega <= 0 is clipped
    assert "e-folding" in ex.table.value


def test_ince_strutt_live_moves_path():
    live = widgets.InceStruttLive(mass_ratio=0.01, amplitude_ratio=0.2)
    q_before = np.array(live._pts.get_xdata())
    live.amplitude_ratio.value = 0.1
    q_after = np.array(live._pts.get_xdata())
    assert np.allclose(q_after, q_before / 2, rtol=1e-12)      # q = 2 B0 / Omega, B0 linear in A0
    B = 6 * 0.1 / (math.pi * 1.03)
    assert np.allclose(q_after, [2 * B / 4, 2 * B / 2, 2 * B * 3 / 4], rtol=1e-12)


# ----------------------------------------------------------------------------- every explorer
#
# One parametrised test over every explorer of stsbook.explorers, discovered from the package:
# it times one redraw (a slider move of a live explorer, one frame of a pre-rendered one) and
# prints the figure against a budget and against a baseline drawn in the same run (never
# asserted), and it checks that the numbers the explorer displays agree with the JSON that the
# CLI prints for the same parameters (an independent path: argument parsing, the library's
# entry point, JSON). Every public function or class of an explorer module must either have a
# case here or be listed as a helper, so a new explorer cannot be forgotten.

import contextlib  # noqa: E402
import importlib  # noqa: E402
import io  # noqa: E402
import json  # noqa: E402
import pkgutil  # noqa: E402
import re  # noqa: E402
import time  # noqa: E402

import stsbook.explorers  # noqa: E402
import stsbook.figures.web as _web  # noqa: E402

#: Public names of the explorer modules that are not explorers: the shared base, the numbers
#: functions the explorers display (checked through the explorers), models and drawing helpers.
HELPERS = {
    "base.frame_explorer", "base.frame_grid_explorer", "base.render_frames", "base.frame_stack", "base.widgets", "base.attach_agg", "base.fast_png", "base.slider_options",
    "base.mass_ratio_slider", "base.amplitude_slider", "base.observe",
    "roll.roll_numbers", "nonlinear.explorer_numbers", "consistent.explorer_numbers",
    "inplane.explorer_numbers", "atmosphere.live_numbers", "drag.drag_numbers", "drag.drag_model_for",
    "tether.render_driven_frame",
}
#: Seconds a live redraw (a slider move) should take to feel interactive, and one pre-rendered
#: frame (the chapters build their frames within the 60-s budget). Printed, never asserted.
LIVE_BUDGET, FRAME_BUDGET = 1.0, 2.0


def _discovered():
    import inspect

    names = []
    for info in pkgutil.iter_modules(stsbook.explorers.__path__):
        mod = importlib.import_module(f"stsbook.explorers.{info.name}")
        for name, obj in vars(mod).items():
            if (not name.startswith("_") and (inspect.isfunction(obj) or inspect.isclass(obj))
                    and obj.__module__ == mod.__name__):
                names.append(f"{info.name}.{name}")
    return sorted(names)


EXPLORERS = [n for n in _discovered() if n not in HELPERS]


def _cli(*argv):
    """``stsbook ARGV --json`` run in this process; the parsed JSON."""
    from stsbook.cli import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main([str(a) for a in argv] + ["--json"])
    assert rc == 0, err.getvalue()
    return json.loads(out.getvalue())


def _num(text):
    """The first number in a displayed string (a '−' minus sign included)."""
    return float(re.search(r"[-+−]?\d+(\.\d*)?([eE][-+]?\d+)?", text).group(0).replace("−", "-"))


def _agree(shown, value, digits):
    """A number displayed with ``digits`` significant digits agrees with the CLI's ``value``."""
    assert _num(shown) == pytest.approx(value, rel=0.51 * 10.0 ** (1 - digits), abs=1e-300), (shown, value)


def _cells(html_text):
    """Rows of a displayed HTML table, as lists of cell texts."""
    rows = re.findall(r"<tr>(.*?)</tr>", html_text)
    return [[re.sub(r"<[^>]+>", "", c) for c in re.findall(r"<t[dh][^>]*>(.*?)</t[dh]>", r)] for r in rows]


def _row(html_text, label):
    return next(r for r in _cells(html_text) if r and r[0].startswith(label))


def _timed(fn):
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def _snapshot(fig):
    """What a frame shows, copied before the explorer clears the figure: texts, lines, colour meshes."""
    from types import SimpleNamespace

    from matplotlib.collections import QuadMesh

    axes = [SimpleNamespace(
        title=ax.get_title(),
        lines=[SimpleNamespace(label=ln.get_label(), marker=ln.get_marker(), color=ln.get_color(),
                               x=np.array(ln.get_xdata(), float), y=np.array(ln.get_ydata(), float))
               for ln in ax.lines],
        meshes=[(np.ma.masked_invalid(c.get_array()).copy(), np.array(c.get_coordinates()))
                for c in ax.collections if isinstance(c, QuadMesh)])
        for ax in fig.axes]
    texts = [t.get_text() for t in fig.findobj(lambda a: hasattr(a, "get_text")) if t.get_text()]
    return SimpleNamespace(axes=axes, texts=texts)


@contextlib.contextmanager
def _frames_seen(monkeypatch):
    """Record what every frame of a pre-rendered explorer shows (the PNG encoder is spied on: each
    wide frame once, before stsbook.explorers.base.render_frames restyles it for the phone set,
    whose PNGs are the palette ones)."""
    from stsbook.figures import web

    seen = []
    original = web.png

    def spy(fig, dpi=None, palette=False, tight=True):
        if not palette:
            seen.append(_snapshot(fig))
        return original(fig, dpi=dpi, palette=palette, tight=tight)
    monkeypatch.setattr(web, "png", spy)
    yield seen


def _texts(frame):
    return frame.texts


# --- live explorers: build, move a slider (the timed redraw), compare the display with the CLI


def _case_RollExplorer(monkeypatch):
    ex = widgets.RollExplorer(omega=4.0, mass_ratio=0.01, amplitude_ratio=0.01, orbits=2.0, n=40)
    seconds = _timed(lambda: setattr(ex.omega_slider, "value", 3.999))
    om, mu, amp, var = ex.params()
    cli = _cli("roll", "--omega", repr(om), "--mass-ratio", repr(mu), "--amplitude", repr(amp), "--variant", var)
    assert ex.numbers() == cli
    shown = dict(re.findall(r'data-key="(\w+)">([^<]*)<', ex.table.value))
    for key, digits in (("b0", 6), ("mathieu_a", 6), ("mathieu_q", 6), ("trace", 10),
                        ("exponent_per_radian", 6), ("e_folding_orbits", 6)):
        _agree(shown[key], cli[key], digits)
    return seconds, 1


def _case_InceStruttLive(monkeypatch):
    live = widgets.InceStruttLive(mass_ratio=0.01, amplitude_ratio=0.2)
    seconds = _timed(lambda: setattr(live.amplitude_ratio, "value", 0.1))
    mu, amp = live.mass_ratio.value, live.amplitude_ratio.value
    rows = _cells(live.table.value)
    assert len(rows) == 3
    for row, om in zip(rows, (4.0, 2.0, 4.0 / 3.0)):
        cli = _cli("roll", "--omega", repr(om), "--mass-ratio", repr(mu), "--amplitude", repr(amp))
        _agree(row[0], om, 4)
        _agree(row[1].split("=")[1], cli["mathieu_a"], 6)
        _agree(row[2].split("=")[1], cli["mathieu_q"], 6)
    return seconds, 1


def _case_NonlinearExplorer(monkeypatch):
    from stsbook.explorers.nonlinear import NonlinearExplorer

    ex = NonlinearExplorer(omega=4.0, mass_ratio=0.01, amplitude_ratio=0.2, phi0_deg=1.0, orbits=2.0)
    seconds = _timed(lambda: setattr(ex.phi0, "value", 2.0))
    om, mu, amp, _ = ex.params()
    # The nonlinear model has no CLI command; its one number with a CLI counterpart is Eq. 19's
    # e-folding time, `stsbook roll`'s (the peaks and tensions are checked in test_dynamics).
    cli = _cli("roll", "--omega", repr(om), "--mass-ratio", repr(mu), "--amplitude", repr(amp))
    _agree(_row(ex.table.value, "Eq. 19 e-folding")[1], cli["e_folding_orbits"], 3)
    assert ex.last_numbers["linear_e_folding_orbits"] == cli["e_folding_orbits"]
    return seconds, 1


def _case_Fig4Live(monkeypatch):
    from stsbook.explorers.atmosphere import Fig4Live

    live = Fig4Live(amplitude_ratio=0.2, orbits=12)
    seconds = _timed(lambda: setattr(live.inclination, "value", 60.0))
    run = ("simulate", "--omega", "4", "--mass-ratio", "0.01", "--amplitude", "0.2", "--orbits", "12",
           "--phi0-deg", "0.02")
    free = _cli(*run)
    atm = _cli(*run, "--atmosphere", "--inclination", repr(live.inclination.value),
               "--tether-diameter-mm", repr(live.diameter.value), "--density-scale", repr(live.density_scale.value))
    table = live.table.value
    _agree(_row(table, "forcing, 1st harmonic")[1], atm["forcing_first_harmonic_deg"], 4)
    _agree(_row(table, "orbits to 1°, parametric only")[1], free["orbits_to_1deg"], 4)
    _agree(_row(table, "orbits to 1°, with atmosphere")[1], atm["orbits_to_1deg"], 4)
    _agree(_row(table, "speed-up to 1°")[1], free["orbits_to_1deg"] / atm["orbits_to_1deg"], 4)
    _agree(_row(table, "e-folding time")[1], atm["e_folding_orbits"], 4)
    # the numbers shown are the case's as_dict(): strict JSON, and the Floquet number the CLI's exactly
    shown = {k: v for k, v in live.numbers.items() if k != "case"}
    assert shown == json.loads(json.dumps(shown, allow_nan=False))
    assert shown["e_folding_orbits"] == atm["e_folding_orbits"] == free["e_folding_orbits"]
    return seconds, 1


def _case_ConsistentExplorer(monkeypatch):
    from stsbook.explorers.consistent import ConsistentExplorer

    ex = ConsistentExplorer(omega=4.0, mass_ratio=0.01, amplitude_ratio=0.01, law="ref4")
    seconds = _timed(lambda: setattr(ex.law, "value", "rupp"))
    point = ("--omega", repr(ex.omega.value), "--mass-ratio", repr(ex.mass_ratio.value),
             "--amplitude", repr(ex.amplitude_ratio.value))
    cons = _cli("roll", *point, "--model", "consistent", "--law", "rupp")
    paper = _cli("roll", *point)
    row = _row(ex.table.value, "consistent")
    _agree(row[1], cons["pumping_ratio"], 4)
    _agree(row[2], cons["growth_rate"], 5)
    _agree(row[3], cons["e_folding_orbits"], 4)
    row = _row(ex.table.value, "paper (Eq. 19)")
    _agree(row[2], paper["exponent_per_radian"], 5)
    _agree(row[3], paper["e_folding_orbits"], 4)
    return seconds, 1


def _case_DragLive(monkeypatch):
    from stsbook.explorers.drag import DragLive

    live = DragLive()
    seconds = _timed(lambda: setattr(live.sliders["altitude_km"], "value", 250.0))
    p = live.inputs()
    assert p["drag_coefficient"] == 0.0                    # 0 on the slider: free-molecular, the CLI default
    cli = _cli("roll", "--omega", "4", "--mass-ratio", repr(p["mass_ratio"]), "--amplitude",
               repr(p["amplitude_ratio"]), "--drag", "--tether-diameter-mm", repr(p["tether_diameter_mm"]),
               "--subsatellite-diameter-m", repr(p["subsatellite_diameter_m"]), "--altitude-km",
               repr(p["altitude_km"]), "--inclination", repr(p["inclination_deg"]), "--density-scale",
               repr(p["density_scale"]))
    assert live.numbers == cli
    table = live.table.value
    for label, key, digits in (("tilt", "tilt_deg", 3), ("drag damping", "drag_damping_per_radian", 3),
                               ("growth without drag", "exponent_per_radian", 3),
                               ("growth with drag", "growth_rate_with_drag_per_radian", 3),
                               ("roll frequency", "roll_frequency_with_drag", 5)):
        _agree(_row(table, label)[1], cli[key], digits)
    assert _row(table, "verdict")[1] == ("stable" if cli["stable_with_drag"] else "grows")
    return seconds, 1


def _case_InplaneExplorer(monkeypatch):
    from stsbook.explorers.inplane import InplaneExplorer

    ex = InplaneExplorer(omega=5.3, mass_ratio=0.01, amplitude_ratio=0.1, n=40)
    seconds = _timed(lambda: setattr(ex.gains[0], "value", 1.0))
    om, mu, amp, gains = ex.params()
    cli = _cli("inplane", "--omega", repr(om), "--mass-ratio", repr(mu), "--amplitude", repr(amp),
               "--gains", ",".join(repr(g) for g in gains))
    assert ex.numbers == cli
    shown = re.findall(r"([-+]\d\.\d{4})([-+]\d\.\d{4})j", _row(ex.table.value, "multipliers")[1])
    assert len(shown) == 4
    for (re_s, im_s), (re_c, im_c) in zip(shown, cli["multipliers"]):
        assert float(re_s) == pytest.approx(re_c, abs=5.1e-5) and float(im_s) == pytest.approx(im_c, abs=5.1e-5)
    _agree(_row(ex.table.value, "largest |s|")[1], max(abs(complex(*s)) for s in cli["multipliers"]), 6)
    return seconds, 1


# --- pre-rendered explorers: build (timed per frame), compare what the frames show with the CLI


def _frames(monkeypatch, build):
    with _frames_seen(monkeypatch) as seen:
        t0 = time.perf_counter()
        box = build()
        seconds = (time.perf_counter() - t0) / len(box.frames)
    assert len(seen) == len(box.frames) == len(box.values) and len(set(box.frames)) == len(box.frames)
    return box, seen, seconds


def _case_fig2_explorer(monkeypatch):
    box, seen, seconds = _frames(monkeypatch, lambda: widgets.fig2_explorer(amplitudes=(0.01, 0.2), n=30, dpi=30,
                                                                         initial=0.2))
    fig = seen[-1]                                              # A0/lc = 0.2
    ax = next(a for a in fig.axes if "zoom" in a.title and "4" in a.title)
    z, coords = ax.meshes[0]
    z = z.reshape(coords.shape[0] - 1, -1)
    i, j = np.unravel_index(np.ma.argmin(z), z.shape)       # the fastest growth shown
    corners = coords[i:i + 2, j:j + 2].reshape(4, 2)
    om, mu = (float(v) for v in corners.mean(axis=0))          # the cell's centre (a uniform grid)
    cli = _cli("roll", "--omega", repr(om), "--mass-ratio", repr(mu), "--amplitude", "0.2")
    assert z[i, j] == pytest.approx(math.log10(cli["e_folding_orbits"]), abs=1e-6)
    return seconds, len(box.frames)


def _case_fig3_explorer(monkeypatch):
    box, seen, seconds = _frames(monkeypatch, lambda: widgets.fig3_explorer(amplitudes=(0.1, 0.2), orbits=2.0,
                                                                         dpi=30))
    for fig, amp in zip(seen, box.values):
        title = next(t for t in _texts(fig) if "e-folding" in t)
        cli = _cli("roll", "--omega", "4", "--mass-ratio", "0.01", "--amplitude", repr(amp))
        _agree(title.split("e-folding")[1], cli["e_folding_orbits"], 3)
    return seconds, len(box.frames)


def _case_ince_strutt_explorer(monkeypatch):
    box, seen, seconds = _frames(monkeypatch, lambda: widgets.ince_strutt_explorer(amplitudes=(0.1, 0.2), dpi=30))
    for fig, amp in zip(seen, box.values):
        marks = [ln for ln in fig.axes[0].lines if ln.marker == "o" and ln.color == "C1"]
        assert len(marks) == 3
        for ln, om in zip(marks, (4.0, 2.0, 4.0 / 3.0)):
            cli = _cli("roll", "--omega", repr(om), "--mass-ratio", "0.01", "--amplitude", repr(amp))
            assert ln.x[0] == pytest.approx(cli["mathieu_q"], rel=1e-12)
            assert ln.y[0] == pytest.approx(cli["mathieu_a"], rel=1e-12)
    return seconds, len(box.frames)


def _case_pumping_explorer(monkeypatch):
    from stsbook.explorers.consistent import pumping_explorer

    box, seen, seconds = _frames(monkeypatch, lambda: pumping_explorer(mass_ratios=(0.01, 1.0), dpi=30))
    for fig, mu in zip(seen, box.values):
        for label, flags in (("consistent, Ref. 4", ("--law", "ref4")), ("consistent, Rupp", ("--law", "rupp")),
                             ("consistent, constant length", ("--length", "constant"))):
            ln = next(ln for ln in fig.axes[0].lines if ln.label == label)
            k = int(np.argmin(np.abs(ln.x - 4.2)))
            om, ratio = ln.x[k], ln.y[k]
            cli = _cli("roll", "--omega", repr(float(om)), "--mass-ratio", repr(mu), "--amplitude", "0.01",
                       "--model", "consistent", *flags)
            assert ratio == pytest.approx(cli["pumping_ratio"], rel=1e-9), label
    return seconds, len(box.frames)


def _case_drag_static_explorer(monkeypatch):
    from stsbook.explorers.drag import drag_static_explorer

    box, seen, seconds = _frames(monkeypatch, lambda: drag_static_explorer(dpi=30))
    for fig, d in zip(seen, box.values):
        for title in (t for t in _texts(fig) if "tilt" in t):
            mu = _num(title.split("ms/mt =")[1])
            cli = _cli("roll", "--omega", "4", "--mass-ratio", repr(mu), "--amplitude", "0.01", "--drag",
                       "--tether-diameter-mm", repr(d))
            assert title.endswith(f"tilt {cli['tilt_deg']:.1f}°")
    return seconds, len(box.frames)


def _case_inplane_static_explorer(monkeypatch):
    from stsbook.explorers.inplane import inplane_static_explorer

    box, seen, seconds = _frames(monkeypatch, lambda: inplane_static_explorer(amplitudes=(0.1, 0.3), n=24,
                                                                             dpi=30))
    for fig, amp in zip(seen, box.values):
        for label, law in (("LQR (Ref. 4 form)", "ref4"), ("Rupp (Ref. 2 form)", "rupp")):
            ln = next(ln for ln in fig.axes[0].lines if ln.label == label)
            k = int(np.argmax(ln.y))                            # the fastest growth shown
            om, growth = float(ln.x[k]), float(ln.y[k])
            cli = _cli("inplane", "--omega", repr(om), "--mass-ratio", "0.01", "--amplitude", repr(amp),
                       "--law", law)
            # the frames' scan is vectorised RK4 with 96 steps a period; the CLI integrates to 1e-10
            assert growth == pytest.approx(2 * math.pi * cli["growth_rate"], rel=1e-3, abs=1e-4), label
    return seconds, len(box.frames)


def _case_fig4_static_explorer(monkeypatch):
    from stsbook.explorers.atmosphere import fig4_static_explorer

    box, seen, seconds = _frames(monkeypatch, lambda: fig4_static_explorer(inclinations=(30.0, 90.0), orbits=12,
                                                                          dpi=30))
    run = ("simulate", "--omega", "4", "--mass-ratio", "0.01", "--amplitude", "0.2", "--orbits", "12",
           "--phi0-deg", "0.02")
    free = _cli(*run)
    for fig, inc in zip(seen, box.values):
        title = next(t for t in _texts(fig) if "sooner" in t)
        atm = _cli(*run, "--atmosphere", "--inclination", repr(inc))
        _agree(title.split("to 1°")[1], free["orbits_to_1deg"] / atm["orbits_to_1deg"], 3)
    return seconds, len(box.frames)


def _case_modes_explorer(monkeypatch):
    from stsbook.explorers.modes import modes_explorer

    box, seen, seconds = _frames(monkeypatch, lambda: modes_explorer(mass_ratios=(0.01, 1.0), dpi=30))
    for fig, mu in zip(seen, box.values):
        cli = _cli("modes", "--mass-ratio", repr(mu))
        shown = dict(re.findall(r"\$\\Omega_(\d+) = ([\d.]+)\$", " ".join(_texts(fig))))
        assert shown, _texts(fig)
        for k, text in shown.items():
            _agree(text, cli["in_plane"][int(k) - 1], 4)
    return seconds, len(box.frames)


def _driven_corners():
    """The stored driven-tether sweep cut to its corners (smallest and largest ms/mt and A0/lc)."""
    from stsbook.tether.chain_theory import load_sweeps

    data = dict(load_sweeps())
    mus = sorted({r["mass_ratio"] for r in data["driven"]})
    amps = sorted({r["amplitude_ratio"] for r in data["driven"]})
    data["driven"] = [r for r in data["driven"] if r["mass_ratio"] in (mus[0], mus[-1])
                      and r["amplitude_ratio"] in (amps[0], amps[-1])]
    assert len(data["driven"]) == 4
    return data


def _case_driven_explorer(monkeypatch):
    from stsbook.explorers.tether import driven_explorer

    box, seen, seconds = _frames(monkeypatch, lambda: driven_explorer(_driven_corners(), dpi=20))
    # The chain's own growth is the stored sweep's (scripts/tether_sweeps.py; `stsbook tether` runs one
    # in minutes); the Eq. 19 growth each frame shows beside it is `stsbook roll`'s.
    for fig, (mu, amp) in zip(seen, box.values):
        title = next(t.replace("\u00a0", " ") for t in _texts(fig) if "Eq.\u00a019" in t and "growth" in t)
        cli = _cli("roll", "--omega", "4", "--mass-ratio", repr(mu), "--amplitude", repr(amp))
        growth = 0.0 if cli["stable"] else 2 * math.pi * cli["exponent_per_radian"]
        assert abs(_num(title.split("Eq. 19")[1]) - growth) <= 5.1e-4, title
    return seconds, len(box.frames)


def _baseline_redraw():
    """The cheapest redraw: one line on a 6.4 x 3.8 in figure, encoded as PNG (same run, same machine)."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 3.8), layout="constrained")
    fig.add_subplot().plot([0, 1], [0, 1])
    return min(_timed(lambda: _web.to_png(fig, dpi=72)) for _ in range(3))


def test_every_explorer_has_a_case():
    """Discovery finds the explorers, and each has a case below (a new explorer fails here)."""
    assert {"roll.RollExplorer", "roll.fig2_explorer", "tether.driven_explorer"} <= set(EXPLORERS)
    assert HELPERS <= set(_discovered()), f"stale HELPERS: {sorted(HELPERS - set(_discovered()))}"
    missing = [n for n in EXPLORERS if f"_case_{n.split('.')[1]}" not in globals()]
    assert not missing, f"explorers without a budget-and-CLI case in tests/test_widgets.py: {missing}"


@pytest.mark.slow
@pytest.mark.parametrize("name", EXPLORERS)
def test_explorer_redraw_budget_and_cli_parity(name, monkeypatch, capsys):
    # the wide frames only, as Jupyter builds them: the numbers a frame shows are the same in its
    # phone frame, whose build the phone-frame tests above check
    monkeypatch.delenv(_web.PHONE_ENV)
    case = globals().get(f"_case_{name.split('.')[1]}")
    assert case is not None, f"{name} has no case: add _case_{name.split('.')[1]} to tests/test_widgets.py"
    seconds, frames = case(monkeypatch)
    base = _baseline_redraw()
    kind, budget = ("frame", FRAME_BUDGET) if frames > 1 else ("redraw", LIVE_BUDGET)
    with capsys.disabled():
        print(f"\n[benchmark] {name}: {seconds:.3f} s per {kind} ({frames} built), budget {budget:g} s "
              f"({seconds / budget:.0%}); {seconds / base:.1f}x a one-line PNG redraw ({base * 1e3:.1f} ms)")
