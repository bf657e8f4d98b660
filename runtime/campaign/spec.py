"""What a campaign varies (`--vary KEY=LO:HI | KEY=V1,V2,...`) and the draw of each sample.

Sample i draws from numpy default_rng([campaign seed, i]), in the order the keys were given: a
uniform value in [LO, HI) for a range, one of the values for a list; then the plant seed (the
misalignment directions, ripple phases and sensor noise, `[simulation] seed`). A sample's draw
depends on its index alone, so that a rerun with more samples keeps the first ones.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from mrmgen.config import ConfigError
from mrmgen.overrides import check_key, format_value, parse_value

SEED_RANGE = 2**31 - 1
MAX_SAMPLES = 100_000  # every sample's configuration is checked before the run (about 1 ms each)
#: keys a campaign sets itself: the duration is --duration, the plant seed is drawn per sample
NOT_VARIED = {
    "simulation.duration": "a campaign's duration is --duration",
    "simulation.seed": "the plant seed is drawn per sample (--seed sets the campaign's draw)",
}


@dataclass(frozen=True)
class Vary:
    key: str  # "section.key"
    low: float | None = None  # a range [low, high)
    high: float | None = None
    values: tuple[Any, ...] = ()  # or a choice

    @property
    def is_range(self) -> bool:
        return self.low is not None

    def text(self) -> str:
        """The canonical --vary text (stored in the campaign folder's manifest)."""
        if self.is_range:
            return f"{self.key}={self.low!r}:{self.high!r}"
        return f"{self.key}=" + ",".join(format_value(v) for v in self.values)

    def draw(self, rng: np.random.Generator) -> Any:
        if self.low is not None and self.high is not None:
            return float(rng.uniform(self.low, self.high))
        return self.values[int(rng.integers(len(self.values)))]


def parse_vary(text: str, source: str = "--vary") -> Vary:
    key, eq, rhs = text.partition("=")
    key = key.strip()
    if not eq or not rhs.strip():
        raise ConfigError(source, text, "expected KEY=LO:HI or KEY=V1,V2,...")
    check_key(key, source)
    if key in NOT_VARIED:
        raise ConfigError(source, key, f"cannot be varied: {NOT_VARIED[key]}")
    if ":" in rhs and "," not in rhs:
        lo_text, _, hi_text = rhs.partition(":")
        try:
            lo, hi = float(lo_text), float(hi_text)
        except ValueError:
            raise ConfigError(source, key, f"range bounds must be numbers, got {rhs!r}") from None
        if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
            raise ConfigError(source, key, f"range needs finite LO < HI, got {rhs!r}")
        return Vary(key, lo, hi)
    texts = [v.strip() for v in rhs.split(",")]
    if "" in texts:
        raise ConfigError(source, key, f"an empty value in the list {rhs!r}")
    return Vary(key, values=tuple(parse_value(v) for v in texts))


def parse_varies(texts: list[str] | tuple[str, ...]) -> list[Vary]:
    """Every --vary option, each key at most once."""
    varies: list[Vary] = []
    for text in texts:
        v = parse_vary(text)
        if any(v.key == seen.key for seen in varies):
            raise ConfigError("--vary", v.key, "given twice; give each key once")
        varies.append(v)
    return varies


def draw(varies: list[Vary], seed: int, index: int) -> tuple[int, dict[str, Any]]:
    """(plant seed, {key: value}) of sample `index`."""
    rng = np.random.default_rng([seed, index])
    values = {v.key: v.draw(rng) for v in varies}
    return int(rng.integers(SEED_RANGE)), values
