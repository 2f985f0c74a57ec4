"""dqanim.verify: the render check of `dqanim verify` (preview/render_check.hpp) from Python —
the same frames missing, damaged and foreign as the command names, and what to redo."""

import re

import pytest

import dqanim

SCENE = "tests/cluster/helix_48.json"  # 48 frames of 160x120


@pytest.fixture
def rendered(gl, cli, tmp_path):
    """A folder `dqanim render` wrote, the whole 48 frames."""
    out = tmp_path / "frames"
    cli("render", SCENE, "-o", out, "-q")
    return out


def cli_verify(cli, directory, *args):
    result = cli("verify", directory, *args, check=False)
    return result.returncode, result.stdout.decode()


def test_a_complete_render_verifies_with_and_without_its_scene(rendered, source_dir):
    check = dqanim.verify(rendered)
    assert isinstance(check, dqanim.RenderCheck)
    assert check.complete and check.frames == 48 and check.recorded == 48
    assert check.missing == check.damaged == check.foreign == check.to_redo == []
    assert check.identity["size"] == (160, 120) and check.identity["frames"] == 48
    assert check.identity["png"] == "fast"
    assert repr(check) == "<dqanim.RenderCheck: complete, all 48 frames>"
    by_path = dqanim.verify(rendered, source_dir / SCENE)
    by_scene = dqanim.verify(rendered, dqanim.load_scene(source_dir / SCENE))
    assert by_path.complete and by_scene.complete and by_path.difference == ""


def test_missing_and_damaged_frames_are_the_ones_the_command_names(rendered, cli):
    for i in (10, 11, 12, 40):
        (rendered / f"frame_{i:04d}.png").unlink()
    damaged = rendered / "frame_0020.png"
    damaged.write_bytes(damaged.read_bytes()[:-10])
    check = dqanim.verify(rendered, SCENE)
    assert not check.complete
    assert check.missing == [10, 11, 12, 40] and check.damaged == [20] and check.foreign == []
    assert check.to_redo == [10, 11, 12, 20, 40]
    assert check.redo_frames == "10:12, 20, 40"
    assert "incomplete, 5 of 48 frames need rendering (10:12, 20, 40)" in repr(check)
    status, out = cli_verify(cli, rendered, SCENE)
    assert status == 1
    assert re.search(r"missing \(4\): 10:12, 40 ", out) and re.search(r"damaged \(1\): 20 ", out)
    assert f"--resume --frames {check.to_redo[0]}:{check.to_redo[-1]}" in out


def test_redoing_what_verify_names_completes_the_render(rendered, source_dir):
    for i in (3, 30):
        (rendered / f"frame_{i:04d}.png").unlink()
    scene = dqanim.load_scene(source_dir / SCENE)
    redo = dqanim.verify(rendered, scene).to_redo
    stats = scene.render_frames(rendered, (redo[0], redo[-1]), resume=True, progress=False)
    assert stats["rendered"] == 2 and stats["kept"] == 26
    assert dqanim.verify(rendered, scene).complete


def test_another_size_makes_every_frame_foreign(rendered, source_dir):
    other = dqanim.load_scene(source_dir / SCENE, size=(64, 48))
    check = dqanim.verify(rendered, other)
    assert not check.complete and check.foreign == list(range(48))
    assert "the size was 160x120, now 64x48" in check.difference
    assert dqanim.verify(rendered, SCENE, png="small").difference != ""


def test_sample_draws_frames_again_and_finds_changed_pixels(rendered, source_dir):
    check = dqanim.verify(rendered, SCENE, sample=3)
    assert check.complete and check.sampled == 3
    # Frame 47 replaced by frame 0's bytes, and its record with them: only drawing it shows it.
    last, first = rendered / "frame_0047.png", rendered / "frame_0000.png"
    last.write_bytes(first.read_bytes())
    for record in rendered.glob(".dqanim-render.frames.*"):
        record.unlink()
    assert dqanim.verify(rendered, SCENE).complete  # unrecorded frames: complete PNGs
    check = dqanim.verify(rendered, SCENE, sample=3)
    assert check.damaged == [47] and check.unrecorded == 48


def test_unusable_input_raises_the_command_line_messages(tmp_path, source_dir):
    with pytest.raises(dqanim.Error, match="not a directory"):
        dqanim.verify(tmp_path / "nowhere")
    with pytest.raises(dqanim.Error, match=r"no render manifest \(\.dqanim-render\)"):
        dqanim.verify(tmp_path)
    with pytest.raises(dqanim.Error, match="it needs the scene"):
        dqanim.verify(tmp_path, sample=2)
    with pytest.raises(dqanim.Error, match="png: expected"):
        dqanim.verify(tmp_path, source_dir / SCENE, png="tiny")
    with pytest.raises(dqanim.Error, match="sample: expected a whole number"):
        dqanim.verify(tmp_path, source_dir / SCENE, sample=1.5)
