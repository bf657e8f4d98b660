"""The fuzzy systems of eq. (11)-(14) as NumPy: Table I's consequents and the normalised Gaussian
basis, written from the paper (docs/explanation/model.md, section 2), shared by the Python
reference controller (runtime/controller.py) and the design stage's model of the loop."""

from __future__ import annotations

import numpy as np

# Table I of the paper: rows e = P..N, columns ed = P..N.
_TABLE_I = [
    ["P", "P", "Pm", "Pm", "Z"],
    ["P", "Pm", "Pm", "Z", "Nm"],
    ["Pm", "Pm", "Z", "Nm", "Nm"],
    ["Pm", "Z", "Nm", "Nm", "N"],
    ["Z", "Nm", "Nm", "N", "N"],
]
_LEVEL = {"N": -1.0, "Nm": -0.5, "Z": 0.0, "Pm": 0.5, "P": 1.0}


def table_i_levels() -> np.ndarray:
    """5 x 5 label levels indexed [e label, ed label], labels in increasing order N..P."""
    return np.array([[_LEVEL[c] for c in row] for row in _TABLE_I])[::-1, ::-1]


def fuzzy_basis(values, centres, widths) -> np.ndarray:
    """zeta_k = prod_j mu_jk / sum_k prod_j mu_jk (eq. 13), Gaussian mu, every label combination a
    rule (first input slowest). Leading axes of `values` are batch axes."""
    values = np.asarray(values, float)
    logs = np.zeros((*values.shape[:-1], 1))  # log of the empty product: one rule, weight 1
    for j, (c, w) in enumerate(zip(centres, widths)):
        lj = -0.5 * ((values[..., j, None] - np.asarray(c, float)) / w) ** 2
        logs = (logs[..., :, None] + lj[..., None, :]).reshape(*values.shape[:-1], -1)
    top = logs.max(axis=-1, keepdims=True)
    ex = np.exp(logs - top)  # the log-domain shift cancels in the ratio
    return ex / ex.sum(axis=-1, keepdims=True)
