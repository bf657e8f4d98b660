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


def run(out, **kw):
    return campaign(EXAMPLE, out, 2, seed=3, duration=0.1, vary=VARY, workers=1, processes=False, progress=False, **kw)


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


# ----------------------------------------------------------------------------- links and foreign files
# (issue 29, item 1: a rerun removed everything not named sample-N.parquet through a linked parts/)


def _victim(tmp_path):
    """A folder of the user's that nothing may touch: its files and their bytes."""
    victim = tmp_path / "victim"
    (victim / "sub").mkdir(parents=True)
    (victim / "notes.txt").write_text("keep me")
    (victim / "sub" / "data.bin").write_bytes(b"\1\2\3")
    (victim / "sample-000001.parquet").write_bytes(b"not a part of any campaign")
    return victim


def _contents(root):
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.mark.parametrize("name", ["parts", "build"])
def test_a_linked_parts_or_build_folder_is_refused_and_nothing_behind_it_is_touched(done, tmp_path, name):
    from mrmgen.errors import CampaignDirError

    out = tmp_path / "c"
    shutil.copytree(done, out, symlinks=True)
    victim = _victim(tmp_path)
    before = _contents(victim)
    os.rename(out / name, out / "p0")
    (out / name).symlink_to(victim)
    with pytest.raises(CampaignDirError, match=f"{out / name}: is a symbolic link"):
        run(out)
    assert _contents(victim) == before
    assert os.readlink(out / name) == str(victim)


def test_a_linked_lock_file_is_refused_not_followed(done, tmp_path):
    from mrmgen.errors import CampaignDirError

    out = tmp_path / "c"
    shutil.copytree(done, out, symlinks=True)
    (out / ".lock").unlink(missing_ok=True)
    (out / ".lock").symlink_to(tmp_path / "made-by-the-lock")
    with pytest.raises(CampaignDirError, match="symbolic link"):
        run(out)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["c"]


def test_a_campaign_folder_given_as_a_link_is_refused(done, tmp_path):
    from mrmgen.errors import CampaignDirError

    real = tmp_path / "real"
    shutil.copytree(done, real, symlinks=True)
    (tmp_path / "c").symlink_to(real)
    with pytest.raises(CampaignDirError, match="symbolic link"):
        run(tmp_path / "c")


def test_foreign_files_in_parts_are_left_as_they_are(done, tmp_path):
    """Only a regular file with a part's name is the campaign's to remove (when it is damaged);
    anything else in parts/ is named once and left alone, a link never followed."""
    out = tmp_path / "c"
    shutil.copytree(done, out, symlinks=True)
    victim = _victim(tmp_path)
    before = _contents(victim)
    parts = out / "parts"
    (parts / "notes.txt").write_text("mine")
    (parts / "sample-1.parquet").write_bytes((parts / "sample-000000.parquet").read_bytes())
    (parts / "mine").mkdir()
    (parts / "mine" / "x.txt").write_text("mine too")
    (parts / "link").symlink_to(victim / "notes.txt")
    (parts / "dirlink").symlink_to(victim)
    (parts / ".foo.tmp").write_text("not a temporary file of ours")
    (parts / "sample-000001.parquet").write_bytes(b"")  # damaged: ours, recomputed
    said: list[str] = []
    run(out, say=said.append)
    assert _contents(victim) == before
    assert (parts / "notes.txt").read_text() == "mine" and (parts / "mine" / "x.txt").read_text() == "mine too"
    assert (parts / "sample-1.parquet").exists() and (parts / ".foo.tmp").exists()
    assert os.readlink(parts / "link") == str(victim / "notes.txt") and (parts / "dirlink").is_symlink()
    text = "\n".join(said)
    assert "sample-000001.parquet" in text and "computed again" in text
    for name in ("notes.txt", "sample-1.parquet", "mine", "link", "dirlink"):
        assert f"{parts / name}: " in text and "left as it is" in text, (name, text)


def test_a_folder_at_a_parts_name_is_refused(done, tmp_path):
    from mrmgen.errors import CampaignDirError

    out = tmp_path / "c"
    shutil.copytree(done, out, symlinks=True)
    (out / "parts" / "sample-000001.parquet").unlink()
    (out / "parts" / "sample-000001.parquet").mkdir()
    (out / "parts" / "sample-000001.parquet" / "keep.txt").write_text("mine")
    with pytest.raises(CampaignDirError, match="where the campaign writes a part"):
        run(out)
    assert (out / "parts" / "sample-000001.parquet" / "keep.txt").read_text() == "mine"
