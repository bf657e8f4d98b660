"""The campaign folder's report under planted links, and its files' modes: the figures and the
summary replace a link at their name (never write through it), and every file the campaign
writes has the mode any file the user writes gets."""

from __future__ import annotations

import os
import shutil
import stat

import pytest
from conftest import EXAMPLE, current_umask

from mrmgen.runtime.campaign.runner import campaign

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")

VARY = ["human.stiffness=100:400"]


def run(out):
    return campaign(EXAMPLE, out, 2, seed=3, duration=0.1, vary=VARY, workers=1, processes=False, progress=False)


@pytest.fixture(scope="module")
def done(tmp_path_factory):
    out = tmp_path_factory.mktemp("camp") / "c"
    run(out)
    return out


def test_a_rerun_replaces_links_in_figures_never_follows_them(done, tmp_path):
    out = tmp_path / "c"
    shutil.copytree(done, out, symlinks=True)
    victim = tmp_path / "victim"
    victim.write_text("keep me")
    names = sorted(p.name for p in (out / "figures").iterdir())
    assert names
    for name in names:
        (out / "figures" / name).unlink()
        (out / "figures" / name).symlink_to(f"../../{'victim' if name == names[0] else 'made_' + name}")
    (out / "summary.json").unlink()
    (out / "summary.json").symlink_to("../victim")
    run(out)
    assert victim.read_text() == "keep me"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["c", "victim"]
    for p in [out / "summary.json", *(out / "figures").iterdir()]:
        assert not p.is_symlink(), p


def test_a_linked_figures_folder_is_replaced(done, tmp_path):
    out = tmp_path / "c"
    shutil.copytree(done, out, symlinks=True)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    shutil.rmtree(out / "figures")
    (out / "figures").symlink_to("../elsewhere")
    run(out)
    assert list(elsewhere.iterdir()) == []
    assert (out / "figures").is_dir() and not (out / "figures").is_symlink()
    assert any((out / "figures").iterdir())


def test_every_campaign_file_has_the_mode_of_a_file_the_user_writes(done):
    expected = 0o666 & ~current_umask()
    for dirpath, _, filenames in os.walk(done):
        if "build" in os.path.relpath(dirpath, done).split(os.sep):
            continue  # the compiled controllers: the compiler's modes
        for name in filenames:
            mode = stat.S_IMODE(os.stat(os.path.join(dirpath, name)).st_mode)
            assert mode == expected, (os.path.join(dirpath, name), oct(mode))
