"""The campaign's report: DIR/summary.json, a printed table and DIR/figures/.

Acceptance rate overall, per criterion and per bin of each varied key (five equal bins of a
range, one per value of a list); the worst samples by each metric with the `mrmgen simulate`
command that reproduces each; acceptance against each varied key and a scatter of the intention
error ratio against the force ratio coloured by the verdict.
"""

from __future__ import annotations

import json
import shlex
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from mrmgen.overrides import format_value
from mrmgen.runtime.campaign.sample import JUDGED, VERDICT
from mrmgen.runtime.campaign.spec import Vary
from mrmgen.runtime.campaign.store import write_atomic
from mrmgen.runtime.simulation.verdict import ACCEPT_FORCE_RATIO, ACCEPT_INTENTION_RATIO, json_safe

BINS = 5
WORST = 3  # samples listed per metric
# metric, and whether larger is worse (all of these: errors, ratios, torque, failures)
WORST_METRICS = (
    "intention_error_ratio",
    "force_ratio_end",
    "max_abs_torque_nm",
    "rms_joint_error_rad",
    "status_errors",
)


def reproduce_command(identity: dict, row: dict, varies: list[Vary]) -> str:
    """The `mrmgen simulate` command of one sample (seed, duration and the drawn values)."""
    i = int(row["index"])
    args = ["mrmgen", "simulate", identity["configuration"], "--out", f"reproduce/sample-{i:06d}"]
    args += ["--seed", str(int(row["seed"])), "--duration", repr(float(identity["duration_s"]))]
    args += ["--plant", identity["plant"]]
    for v in varies:
        value = row[v.key]
        value = value.item() if isinstance(value, np.generic) else value
        args += ["--set", f"{v.key}={format_value(value)}"]
    return " ".join(shlex.quote(a) for a in args)


def _rate(accepted: pd.Series) -> float | None:
    return float(accepted.mean()) if len(accepted) else None


CONFIDENCE = 0.95  # of the acceptance rates' intervals


def wilson_interval(accepted: int, samples: int) -> list[float] | None:
    """The Wilson score interval of an acceptance rate: a bin often holds a few samples, where the
    plain rate's normal approximation fails (0 of 3 is not "0 %, certainly")."""
    if samples == 0:
        return None
    from scipy.stats import binomtest

    ci = binomtest(int(accepted), int(samples)).proportion_ci(confidence_level=CONFIDENCE, method="wilson")
    return [float(ci.low), float(ci.high)]


def _rated(sel: pd.Series) -> dict[str, Any]:
    return {"samples": int(len(sel)), "rate": _rate(sel), "interval": wilson_interval(int(sel.sum()), len(sel))}


def _bins(df: pd.DataFrame, v: Vary) -> list[dict[str, Any]]:
    out = []
    if v.is_range:
        assert v.low is not None and v.high is not None
        edges = np.linspace(v.low, v.high, BINS + 1)
        col = df[v.key].astype(float)
        idx = np.clip(np.searchsorted(edges, col, side="right") - 1, 0, BINS - 1)
        for b in range(BINS):
            sel = df["accepted"][idx == b]
            out.append({"bin": [float(edges[b]), float(edges[b + 1])], **_rated(sel)})
    else:
        for value in v.values:
            sel = df["accepted"][df[v.key] == value] if len(df) else df["accepted"]
            out.append({"value": value, **_rated(sel)})
    return out


def judged(df: pd.DataFrame) -> pd.Series:
    """Which rows were judged: all but those shorter than their motion ramp (a campaign written
    before rows said so has every row judged)."""
    if JUDGED not in df.columns:
        return pd.Series(True, index=df.index, dtype=bool)
    return df[JUDGED].astype("boolean").fillna(True).astype(bool)


def summarize(df: pd.DataFrame, varies: list[Vary], identity: dict, samples: int, computed: int, wall_s: float):
    """The report of the finished rows `df`. The rates and bins are of the judged rows only: a
    sample shorter than its motion ramp is counted in `not_judged`, neither accepted nor refused,
    and its criteria (every one "passed", for none was measured) are left out."""
    finished = len(df)
    worst = {}
    for m in WORST_METRICS:  # measured in every sample, judged or not: each reproduces by its command
        if m not in df.columns or not finished:
            continue
        top = df.sort_values(m, ascending=False, na_position="first", kind="stable").head(WORST)
        worst[m] = [
            {"index": int(r["index"]), "value": r[m], "command": reproduce_command(identity, r, varies)}
            for r in top.to_dict("records")
        ]
    df = df[judged(df)] if finished else df
    n = len(df)
    acc = df["accepted"].astype(bool) if n else pd.Series([], dtype=bool)
    verdicts = sorted(c for c in df.columns if c.startswith(VERDICT))
    summary = {
        "campaign": identity,
        "samples_requested": samples,
        "samples_finished": finished,
        "samples_judged": n,
        "not_judged": finished - n,
        "computed_this_run": computed,
        "wall_s_this_run": wall_s,
        "accepted": int(acc.sum()),
        "acceptance_rate": _rate(acc),
        "acceptance_interval": wilson_interval(int(acc.sum()), n),
        "diverged": int(df["diverged"].astype(bool).sum()) if "diverged" in df.columns else 0,
        "criteria": {c[len(VERDICT) :]: _rate(df[c].astype(bool)) for c in verdicts},
        "by_key": {v.key: _bins(df, v) for v in varies},
        "worst": worst,
        "sample_wall_s_mean": float(df["wall_s"].mean()) if n else None,
    }
    return json_safe(summary)


def table(summary: dict) -> str:
    def pct(r):
        return "-" if r is None else f"{100 * r:.1f} %"

    def ci(b):  # the rate with its Wilson interval
        iv = b.get("interval")
        return pct(b["rate"]) + ("" if iv is None else f" ({100 * iv[0]:.0f}-{100 * iv[1]:.0f} %)")

    lines = [
        f"{summary['samples_finished']} of {summary['samples_requested']} samples finished "
        f"({summary['computed_this_run']} run now), {summary['accepted']} accepted: "
        f"{ci({'rate': summary['acceptance_rate'], 'interval': summary.get('acceptance_interval')})}, "
        f"{summary['diverged']} diverged" + _not_judged(summary),
        "",
        "| criterion | accepted |",
        "| --- | --- |",
    ]
    lines += [f"| {k} | {pct(r)} |" for k, r in summary["criteria"].items()]
    for key, bins in summary["by_key"].items():
        lines += ["", f"| {key} | samples | accepted ({100 * CONFIDENCE:.0f} % interval) |", "| --- | --- | --- |"]
        for b in bins:
            label = f"[{b['bin'][0]:.4g}, {b['bin'][1]:.4g})" if "bin" in b else format_value(b["value"])
            lines.append(f"| {label} | {b['samples']} | {ci(b)} |")
    lines += ["", "worst sample by each metric (all in summary.json), and the command that reproduces it:"]
    for m, rows in summary["worst"].items():
        r = rows[0]
        if r["value"] is not None:
            lines.append(f"  {m} = {r['value']:.4g} (#{r['index']}): {r['command']}")
    return "\n".join(lines)


def _not_judged(summary: dict) -> str:
    """The table's word on samples shorter than their motion ramp (none: nothing)."""
    k = summary.get("not_judged", 0)
    if not k:
        return ""
    return (
        f", {k} not judged (their motion ramp, human.ramp_time, is longer than the "
        f"{summary['campaign']['duration_s']:g} s run; the rates are of the judged samples)"
    )


def write(folder: Path, df: pd.DataFrame, varies: list[Vary], summary: dict) -> None:
    text = json.dumps(summary, indent=2, sort_keys=True) + "\n"
    write_atomic(folder / "summary.json", lambda tmp: Path(tmp).write_text(text))
    if len(df):
        write_figures(folder / "figures", df, varies, summary)


def _save(fig, path: Path) -> None:
    """A PNG written beside and renamed onto `path`: a link at `path` is replaced, not followed."""
    write_atomic(path, lambda tmp: fig.savefig(tmp, dpi=80, format="png"))


def write_figures(out: Path, df: pd.DataFrame, varies: list[Vary], summary: dict) -> list[str]:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.ticker import NullFormatter

    if out.is_symlink():  # ours to write: a link there is replaced, never followed
        out.unlink()
    out.mkdir(parents=True, exist_ok=True)
    df = df[judged(df)]  # a sample not judged is neither accepted nor refused
    written = []
    for v in varies:
        fig = Figure(figsize=(5.0, 3.0), layout="constrained")
        FigureCanvasAgg(fig)
        ax = fig.subplots()
        bins = summary["by_key"][v.key]
        labels = [f"{b['bin'][0]:.3g}" if "bin" in b else format_value(b["value"]) for b in bins]
        rates = [100 * b["rate"] if b["rate"] is not None else 0.0 for b in bins]
        lo = [r - 100 * b["interval"][0] if b.get("interval") else 0.0 for r, b in zip(rates, bins)]
        hi = [100 * b["interval"][1] - r if b.get("interval") else 0.0 for r, b in zip(rates, bins)]
        ax.bar(range(len(bins)), rates, color="tab:blue", yerr=[lo, hi], capsize=3, ecolor="0.3")
        for k, b in enumerate(bins):
            ax.text(k, rates[k] + hi[k] + 1, str(b["samples"]), ha="center", fontsize=7)
        ax.set_xticks(range(len(bins)), labels)
        ax.set_ylim(0, 110)
        ax.set_xlabel(v.key + (" (bin start)" if v.is_range else ""))
        ax.set_ylabel(f"accepted (%), {100 * CONFIDENCE:.0f} % Wilson interval")
        name = f"acceptance_{v.key.replace('.', '_')}.png"
        _save(fig, out / name)
        written.append(name)
    if {"intention_error_ratio", "force_ratio_end"} <= set(df.columns):
        fig = Figure(figsize=(5.0, 3.5), layout="constrained")
        FigureCanvasAgg(fig)
        ax = fig.subplots()
        ok = df["accepted"].astype(bool)
        for sel, colour, label in ((ok, "tab:green", "accepted"), (~ok, "tab:red", "refused")):
            ax.scatter(df["force_ratio_end"][sel], df["intention_error_ratio"][sel], s=8, c=colour, label=label)
        ax.axhline(ACCEPT_INTENTION_RATIO, color="grey", ls="--", lw=0.8)  # the acceptance bounds
        ax.axvline(ACCEPT_FORCE_RATIO, color="grey", ls="--", lw=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_minor_formatter(NullFormatter())
        ax.set_xlabel("force ratio, last fifth")
        ax.set_ylabel("intention error ratio")
        ax.legend(fontsize=7)
        _save(fig, out / "intention_vs_force.png")
        written.append("intention_vs_force.png")
    return written
