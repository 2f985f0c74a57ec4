"""dqanim.diff: the dict of `dqanim diff --json` for files, folders and images in memory."""

import json
import shutil

import numpy as np
import pytest

import dqanim


def cli_diff(cli, *args):
    return json.loads(cli("diff", *args, "--json", check=False).stdout)


@pytest.fixture
def frames(tmp_path):
    """Two folders of three PNGs: b differs from a in one pixel of frame 1, and lacks frame 2."""
    rng = np.random.default_rng(3)
    a, b = tmp_path / "a", tmp_path / "b"
    a.mkdir()
    b.mkdir()
    for i in range(3):
        image = rng.integers(0, 256, size=(24, 32, 3), dtype=np.uint8)
        dqanim.Image(image).save(a / f"frame_{i:04d}.png")
        if i == 1:
            image[5, 7] = 255 - image[5, 7]
        if i < 2:
            dqanim.Image(image).save(b / f"frame_{i:04d}.png")
    return a, b


def test_files_give_the_command_line_dict(cli, frames):
    a, b = frames
    same = dqanim.diff(a / "frame_0000.png", b / "frame_0000.png")
    assert same == cli_diff(cli, a / "frame_0000.png", b / "frame_0000.png")
    assert same["result"] == "pass" and same["exit_code"] == 0
    args = (a / "frame_0001.png", b / "frame_0001.png")
    different = dqanim.diff(*args, threshold=4, max_pixels=0)
    assert different == cli_diff(cli, *args, "--threshold", "4", "--max-pixels", "0")
    assert different["result"] == "different" and different["images"][0]["max_delta_x"] == 7
    yiq = dqanim.diff(*args, metric="yiq", ignore_aa=True, max_pixels="1%")
    assert yiq == cli_diff(cli, *args, "--metric", "yiq", "--ignore-aa", "--max-pixels", "1%")


def test_folders_give_the_command_line_dict_with_missing_frames(cli, frames, tmp_path):
    a, b = frames
    got = dqanim.diff(a, b, diff=tmp_path / "diffs")
    shutil.rmtree(tmp_path / "diffs")
    assert got == cli_diff(cli, a, b, "--diff", tmp_path / "diffs")
    assert got["missing"] == ["frame_0002.png"] and got["mode"] == "directory"
    assert (tmp_path / "diffs" / "frame_0001.png").exists()


def test_images_in_memory(frames):
    a, b = frames
    x = dqanim.read_png(a / "frame_0001.png")
    y = dqanim.read_png(b / "frame_0001.png")
    got = dqanim.diff(x, y)
    assert got["expected"] == "<array>" and got["result"] == "different"
    assert got["images"][0]["differing_pixels"] == 1
    assert dqanim.diff(x, x)["result"] == "pass"


def test_bad_input_raises_the_command_line_message(cli, frames):
    a, b = frames
    with pytest.raises(dqanim.Error, match="unknown metric"):
        dqanim.diff(a, b, metric="psnr")
    with pytest.raises(dqanim.Error, match="no such file or directory"):
        dqanim.diff(a / "nope.png", b / "frame_0000.png")
    with pytest.raises(dqanim.Error, match="both be PNG files"):
        dqanim.diff(a, b / "frame_0000.png")
    with pytest.raises(dqanim.Error, match="expected 8-bit values"):
        dqanim.diff(np.zeros((4, 4, 3)), np.zeros((4, 4, 3)))
    with pytest.raises(dqanim.Error, match="an output never replaces an input"):
        dqanim.diff(a / "frame_0001.png", b / "frame_0001.png", diff=a / "frame_0001.png")
