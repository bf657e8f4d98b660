"""What mrmgen removes or replaces is what it wrote, never through a link (issue 29, item 1's
audit beyond the campaign's parts/): tune's check file, the cache's sweeps and prunes, the build
products of a generated folder."""

from __future__ import annotations

import os
import time

from conftest import EXAMPLE

from mrmgen.config import load


def test_tune_never_replaces_a_file_beside_its_output(tmp_path):
    """tune checks the configuration it writes by loading it from beside the output: under a name
    of its own, never a user's file of a guessable name."""
    from mrmgen.runtime.tuning.space import candidates
    from mrmgen.runtime.tuning.write import tuned_config

    chain = load(EXAMPLE)
    out = tmp_path / "out.toml"
    mine = tmp_path / ".out.toml.check.toml"
    mine.write_text("mine")
    tuned_config(chain, EXAMPLE.read_text(), out, candidates(chain, 1, 0)[0], [])
    assert mine.read_text() == "mine"
    assert sorted(p.name for p in tmp_path.iterdir()) == [".out.toml.check.toml"]


def test_the_cache_prunes_and_sweeps_only_its_own_entries(cache_home, tmp_path):
    """An entry is a folder named by its 32-hex key; a scratch folder is a folder. A link or a
    file of another name in the cache root is not the cache's to remove, nor what it points to."""
    from mrmgen.runtime import cache

    victim = tmp_path / "victim"
    victim.mkdir()
    (victim / "figures.zip").write_bytes(b"keep me")
    root = cache.cache_root()
    (root / "notes").mkdir()
    (root / "notes" / "figures.zip").write_bytes(b"mine")
    (root / ("a" * 32)).symlink_to(victim)
    (root / ".build-link").symlink_to(victim)
    old = time.time() - cache.STALE_S - 60
    for p in (root / "notes", root / ".build-link"):
        os.utime(p, (old, old), follow_symlinks=False)
    cache._swept.discard(root)
    cache.sweep(root)
    for i in range(3):
        cache.cached_file(f"{i:032x}", "figures.zip", lambda p: p.write_bytes(b"drawn"))
    cache.prune("figures.zip", 1)
    assert (victim / "figures.zip").read_bytes() == b"keep me"
    assert (root / "notes" / "figures.zip").read_bytes() == b"mine"
    assert (root / ("a" * 32)).is_symlink() and (root / ".build-link").is_symlink()
    assert sorted(p.name for p in root.iterdir() if len(p.name) == 32 and p.name != "a" * 32) == [f"{2:032x}"]
