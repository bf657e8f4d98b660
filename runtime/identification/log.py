"""The logged experiment that `mrmgen identify` reads (docs/how-to/identify-friction.md): one row a
sample, CSV or Parquet, columns

    t                      s, evenly spaced
    q_i, qd_i              rad, rad/s: joint angle and speed readings, i = 1..n from the base
    tau_i                  N m: the motor torque command computed at this row and held until the next
    tau_c_i                N m: the joint torque sensor reading at this row
    tau_jf_i (optional)    N m: the human's torque on the motor side (the paper's eq. (1), the
                           "motor" interaction path); 0 when absent

Every joint of the configuration needs its four columns and no column names a joint it lacks;
other columns are ignored. `experiment_log` writes such a log from a simulated Trajectory: the
readings the controller saw, sensor errors included.
"""

from __future__ import annotations

import io
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mrmgen.config import Chain
from mrmgen.errors import LogError

QUANTITIES = ("q", "qd", "tau", "tau_c")  # required per joint, in this order
OPTIONAL = ("tau_jf",)
SUFFIXES = {".csv": "csv", ".parquet": "parquet", ".pq": "parquet"}
_JOINT_COLUMN = re.compile(r"^(q|qd|tau|tau_c|tau_jf)_([0-9]+)$")
EVEN_TOLERANCE = 0.01  # a step of t may differ from the median step by this fraction


def columns(n: int, tau_jf: bool = False) -> list[str]:
    """The columns of an n-joint log, in the order experiment_log writes them."""
    names = ["t"] + [f"{k}_{i}" for k in QUANTITIES for i in range(1, n + 1)]
    return names + ([f"tau_jf_{i}" for i in range(1, n + 1)] if tau_jf else [])


@dataclass(frozen=True)
class ExperimentLog:
    """A read and checked log: arrays of N rows (n columns each for the per-joint ones)."""

    path: str
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    tau: np.ndarray
    tau_c: np.ndarray
    tau_jf: np.ndarray | None  # None: the log has no tau_jf columns

    @property
    def sample_period(self) -> float:
        return float(np.median(np.diff(self.t)))


def _frame(path: Path):
    import pandas as pd

    kind = SUFFIXES.get(path.suffix.lower())
    if kind is None:
        raise LogError(f"{path}: not a log: the name must end in .csv or .parquet")
    try:
        return pd.read_csv(path) if kind == "csv" else pd.read_parquet(path)
    except FileNotFoundError:
        raise LogError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise LogError(f"{path}: a folder, not a log") from None
    except Exception as exc:  # pandas and pyarrow raise many kinds for a damaged file
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise LogError(f"{path}: cannot be read as {kind.upper() if kind == 'csv' else 'Parquet'}: {first}") from None


def _numbers(path: Path, frame, name: str) -> np.ndarray:
    """Column `name` as finite floats, or a LogError naming the column and the first bad row."""
    col = frame[name]
    try:
        values = np.asarray(col, dtype=float)
    except (TypeError, ValueError):
        bad = next(k for k, x in enumerate(col) if not _is_number(x))
        raise LogError(f"{path}: column {name}, row {bad + 1}: not a number ({col.iloc[bad]!r})") from None
    finite = np.isfinite(values)
    if not finite.all():
        bad = int(np.argmin(finite))
        raise LogError(f"{path}: column {name}, row {bad + 1}: not a finite number ({values[bad]!r})")
    return values


def _is_number(x) -> bool:
    try:
        float(x)
    except (TypeError, ValueError):
        return False
    return True


def read_log(path, chain: Chain, min_rows: int = 2) -> ExperimentLog:
    """The log at `path` for the n joints of `chain`, checked: every required column there, none
    for a joint beyond n, every value finite, t increasing evenly, at least `min_rows` rows."""
    path = Path(path)
    frame = _frame(path)
    n = chain.n
    present = {str(c) for c in frame.columns}
    for c in sorted(present):
        m = _JOINT_COLUMN.match(c)
        if m and not 1 <= int(m.group(2)) <= n:
            raise LogError(f"{path}: column {c}: the configuration {chain.name} has {n} joints (columns _1 to _{n})")
    for name in columns(n):
        if name not in present:
            raise LogError(f"{path}: no column {name} (a log of {n} joints has {', '.join(columns(n)[: 1 + 4])}, ...)")
    jf = [f"tau_jf_{i}" for i in range(1, n + 1)]
    has_jf = [c in present for c in jf]
    if any(has_jf) and not all(has_jf):
        raise LogError(f"{path}: no column {jf[has_jf.index(False)]} (tau_jf is given for every joint or none)")
    rows = len(frame)
    if rows < min_rows:
        raise LogError(f"{path}: {rows} rows; identification needs at least {min_rows}")
    t = _numbers(path, frame, "t")
    step = np.diff(t)
    if not np.all(step > 0):
        bad = int(np.argmin(step > 0)) + 1
        raise LogError(f"{path}: column t, row {bad + 1}: not after the row before ({t[bad]!r} after {t[bad - 1]!r})")
    median = float(np.median(step))
    uneven = np.abs(step - median) > EVEN_TOLERANCE * median
    if uneven.any():
        bad = int(np.argmax(uneven)) + 1
        raise LogError(
            f"{path}: column t, row {bad + 1}: a step of {step[bad - 1]:.6g} s where the log's is {median:.6g} s "
            f"(identification needs evenly spaced samples)"
        )

    def block(kind: str) -> np.ndarray:
        return np.column_stack([_numbers(path, frame, f"{kind}_{i}") for i in range(1, n + 1)])

    return ExperimentLog(
        str(path), t, block("q"), block("qd"), block("tau"), block("tau_c"), block("tau_jf") if all(has_jf) else None
    )


# ----------------------------------------------------------------------------- writing


def log_frame(t, q, qd, tau, tau_c, tau_jf=None):
    """The log's columns as a pandas DataFrame (the arrays N x n, t of length N)."""
    import pandas as pd

    n = np.asarray(q).shape[1]
    data = {"t": np.asarray(t, float)}
    for kind, block in (("q", q), ("qd", qd), ("tau", tau), ("tau_c", tau_c), ("tau_jf", tau_jf)):
        if block is None:
            continue
        for i in range(n):
            data[f"{kind}_{i + 1}"] = np.asarray(block, float)[:, i]
    return pd.DataFrame(data)


def log_bytes(frame, kind: str = "parquet") -> bytes:
    """The file contents of a log: Parquet, or CSV with every double written exactly."""
    if kind == "csv":
        return frame.to_csv(index=False, float_format="%.17g", lineterminator="\n").encode()
    buf = io.BytesIO()
    frame.to_parquet(buf, index=False)
    return buf.getvalue()


def experiment_log(tr) -> object:
    """The log (a DataFrame) of a simulated Trajectory `tr`: what the controller read, i.e. the
    true q, qd, tau_c plus the run's sensor errors (runtime/simulation/sensors.py, drawn again
    from the run's seed), and the commands. On the "motor" plant path the human's torque does not
    reach the torque sensors, so tau_jf = J(q)^T f is written from the readings too (the
    configured Jacobian, as the controller computes it)."""
    from mrmgen.runtime.simulation.sensors import sensor_errors

    chain, n, N = tr.chain, tr.chain.n, len(tr.t)
    e = sensor_errors(chain.plant, n, int(tr.settings["seed"]), N)
    q, qd, tau_c = tr.q + e[:, :n], tr.qd + e[:, n : 2 * n], tr.tau_c + e[:, 2 * n : 3 * n]
    tau_jf = None
    if chain.plant.interaction_path == "motor":
        from mrmgen.runtime.reference import ReferenceModel

        force = tr.force + e[:, 3 * n :]
        tau_jf = np.einsum("kan,ka->kn", ReferenceModel(chain).jacobian_many(q), force)
    return log_frame(tr.t, q, qd, tr.tau, tau_c, tau_jf)
