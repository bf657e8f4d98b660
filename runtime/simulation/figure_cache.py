"""The figures of a run, drawn once per content: a rerun whose trajectory, metrics and chain are
the same, drawn by the same plotting code and matplotlib, reads the PNGs back from the user's
cache (runtime/cache.py) instead of drawing them again.

The key hashes the logged arrays themselves, not the configuration, so any change anywhere
upstream that moves one sample draws the figures anew. Only the newest `KEEP` sets are kept.
"""

from __future__ import annotations

import hashlib
import io
import json
import tempfile
import zipfile
from pathlib import Path

import numpy as np

FILENAME = "figures.zip"
KEEP = 16  # sets of figures (about 0.6 MB each for two joints)
_LOGGED = ("t", "q", "q_d", "q_h", "tau", "force", "x", "x_hd", "x_hat", "status", "z", "w_t", "w2", "x0")


def figure_names(tr) -> list[str]:
    """The files `plots.write_figures(tr, ...)` writes, in order, without drawing them (nor
    importing matplotlib): metrics.json lists them before they are drawn."""
    names = [
        "fig1_joint_positions.png",
        "fig2_intention_error.png",
        "fig3_tracking_errors.png",
        "fig4_control_torques.png",
        *(["fig5_fuzzy_weights.png"] if len(tr.w2) else []),
        "fig6_membership_functions.png",
        "fig7_intention_estimate.png",
        "fig8_interaction_force.png",
        *(["fig9_impedance_error.png"] if tr.z is not None else []),
        "fig10_verdict.png",
    ]
    return names + (["fig11_status_codes.png"] if np.any(tr.status) else [])


def figures_key(tr, m: dict) -> str:
    """SHA-256 of everything `plots.write_figures(tr, _, m)` reads, and of what draws it."""
    from mrmgen.runtime.build import generator_digest, installed_version  # plots.py is among the sources

    chain = tr.chain
    sections = {k: v.as_dict() for k, v in sorted(chain.sections.items())}  # human and plant too
    h = hashlib.sha256(f"figures\nmatplotlib {installed_version('matplotlib')}\n{generator_digest()}\n".encode())
    h.update(json.dumps([chain.canonical(), sections, tr.settings, m], sort_keys=True, default=repr).encode())
    for name in _LOGGED:
        value = getattr(tr, name)
        a = np.ascontiguousarray(value) if value is not None else np.zeros(0)
        h.update(f"\n{name} {a.dtype.str} {a.shape}\n".encode() + a.tobytes())
    return h.hexdigest()[:32]


def figure_files(tr, m: dict) -> dict[str, bytes]:
    """File name -> PNG bytes of the figures of `tr`, in drawing order."""
    from mrmgen.runtime.cache import cached_file, prune

    def draw(out: Path) -> None:
        from mrmgen.runtime.simulation.plots import write_figures

        with tempfile.TemporaryDirectory(prefix="mrmgen-figures-") as tmp, zipfile.ZipFile(out, "w") as z:
            for name in write_figures(tr, Path(tmp), m):
                z.write(Path(tmp) / name, name)  # stored: PNGs are compressed already

    path = cached_file(figures_key(tr, m), FILENAME, draw)
    data = path.read_bytes()  # before pruning, which may remove an older entry, never this one
    prune(FILENAME, KEEP, keep_also=path.parent)
    with zipfile.ZipFile(io.BytesIO(data)) as z:
        return {name: z.read(name) for name in z.namelist()}
