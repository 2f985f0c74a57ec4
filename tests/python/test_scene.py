"""dqanim.Scene: poses, frames, strobes, sheets and glTF exports that are the command line's,
byte for byte; its errors; two threads on one scene."""

import hashlib
import json
import threading

import numpy as np
import pytest

import dqanim

HELIX = "scenes/helix_cube.json"
# A label, ghosts and trails, a linkage: the parts drawn outside the bodies.
SCENES = [HELIX, "scenes/sclerp_keyframes.json", "scenes/bennett_6_24.json",
          "scenes/parent_child.json"]


def cli_frame(cli, tmp_path, scene, frame, *extra):
    out = tmp_path / f"cli-{abs(hash((scene, frame, extra)))}"
    cli("render", scene, "--frames", f"{frame}:{frame}", "-o", out, "-q", *extra)
    return out / f"frame_{frame:04d}.png"


@pytest.mark.parametrize("scene", SCENES)
def test_render_is_the_pixels_dqanim_render_writes(scene, gl, cli, tmp_path, source_dir):
    s = dqanim.load_scene(source_dir / scene)
    frame = s.frame_count // 2
    image = s.render(frame)
    assert isinstance(image, dqanim.Image) and image.dtype == np.uint8
    assert image.shape == (s.size[1], s.size[0], 3)
    expected = dqanim.read_png(cli_frame(cli, tmp_path, scene, frame))
    np.testing.assert_array_equal(np.asarray(image), np.asarray(expected))


def test_write_frame_and_render_frames_write_the_command_line_bytes(gl, cli, tmp_path, source_dir):
    s = dqanim.load_scene(source_dir / HELIX, size=(160, 120))
    s.write_frame(7, tmp_path / "one.png")
    cli_dir = tmp_path / "cli"
    cli("render", HELIX, "--frames", "5:9", "--size", "160x120", "-o", cli_dir, "-q")
    assert (tmp_path / "one.png").read_bytes() == (cli_dir / "frame_0007.png").read_bytes()
    seen = []
    stats = s.render_frames(tmp_path / "py", frames=range(5, 10),
                            progress=lambda done, total: seen.append((done, total)))
    assert stats["rendered"] == 5 and stats["written"] == 5
    assert seen[-1] == (5, 5)
    names = sorted(p.name for p in cli_dir.iterdir())
    assert names == sorted(p.name for p in (tmp_path / "py").iterdir())
    for name in names:
        assert (tmp_path / "py" / name).read_bytes() == (cli_dir / name).read_bytes(), name
    # The manifest is the command's: `dqanim render --resume` keeps the Python frames.
    cli("render", HELIX, "--frames", "5:9", "--size", "160x120", "-o", tmp_path / "py", "--resume")
    for name in names:
        assert (tmp_path / "py" / name).read_bytes() == (cli_dir / name).read_bytes(), name
    assert s.render_frames(tmp_path / "py", frames="5:9")["kept"] == 5


def test_render_frames_shows_a_tqdm_bar_when_tqdm_is_installed(gl, tmp_path, source_dir, capsys):
    pytest.importorskip("tqdm", reason="tqdm is not installed (Debian python3-tqdm)")
    s = dqanim.load_scene(source_dir / HELIX, size=(64, 48))
    s.render_frames(tmp_path / "bar", frames=(0, 3))
    assert "4/4" in capsys.readouterr().err


def test_strobe_sheet_and_export_are_the_command_line_files(gl, cli, tmp_path, source_dir):
    scene = "scenes/sclerp_keyframes.json"
    s = dqanim.load_scene(source_dir / scene)
    cli("strobe", scene, "-n", "5", "-o", tmp_path / "strobe.png", "-q")
    np.testing.assert_array_equal(np.asarray(s.strobe(5)),
                                  np.asarray(dqanim.read_png(tmp_path / "strobe.png")))
    cli("strobe", scene, "--sheet", "3x2", "-o", tmp_path / "sheet.png", "-q")
    np.testing.assert_array_equal(np.asarray(s.sheet(3, 2)),
                                  np.asarray(dqanim.read_png(tmp_path / "sheet.png")))
    cli("export", scene, "-o", tmp_path / "cli.glb", "-q")
    s.export_gltf(tmp_path / "py.glb")
    assert (tmp_path / "py.glb").read_bytes() == (tmp_path / "cli.glb").read_bytes()


def test_poses_are_dqanim_poses(cli_json, source_dir):
    scene = "scenes/parent_child.json"
    s = dqanim.load_scene(source_dir / scene)
    frames = cli_json("poses", scene)["frames"]
    cli = np.array([[b["dual_quaternion"] for b in f["bodies"]] for f in frames])
    poses = s.poses()
    assert poses.shape == (s.frame_count, len(s.body_names), 8)
    np.testing.assert_array_equal(poses, cli)
    np.testing.assert_array_equal(s.times(), [f["time"] for f in frames])
    np.testing.assert_array_equal(s.poses(frames=[3, 1]), cli[[3, 1]])
    np.testing.assert_array_equal(s.poses(times=s.times()[[2]]), cli[[2]])
    assert s.body_names == [b["name"] for b in frames[0]["bodies"]]


def test_a_dict_and_json_text_give_the_scene_of_the_file(gl, source_dir):
    text = (source_dir / HELIX).read_text()
    from_text = dqanim.load_scene(text, size=(80, 60))
    from_file = dqanim.load_scene(source_dir / HELIX, size=(80, 60))
    np.testing.assert_array_equal(from_text.render(3), from_file.render(3))
    scene = {"output": {"width": 80, "height": 60, "frames": 4},
             "bodies": [{"name": "cube", "mesh": {"primitive": "cube"}, "motion": {"type": "helix", "alpha": 2, "beta": 0.5,
                                                   "T": 6.283185307179586}}]}
    s = dqanim.load_scene(scene)
    assert s.frame_count == 4 and s.body_names == ["cube"] and s.size == (80, 60)
    assert s.render(1).shape == (60, 80, 3)


def test_render_at_another_size_keeps_the_scene(gl, cli, tmp_path, source_dir):
    s = dqanim.load_scene(source_dir / HELIX)
    small = s.render(10, size=(120, 90))
    assert small.shape == (90, 120, 3)
    expected = dqanim.read_png(cli_frame(cli, tmp_path, HELIX, 10, "--size", "120x90"))
    np.testing.assert_array_equal(np.asarray(small), np.asarray(expected))
    assert s.size == (640, 480)


def test_errors_are_the_command_line_messages(cli, tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"output": {"frames": 3}, "bodies": [{"name": "a", "mesh": {"primitive": "cube"}, "colour": [1, 0, 0]}]}')
    with pytest.raises(dqanim.Error) as raised:
        dqanim.load_scene(bad)
    message = str(raised.value)
    assert message.startswith(str(bad)) and "did you mean" in message
    assert message in cli("poses", bad, check=False).stderr.decode()
    with pytest.raises(dqanim.Error, match="no-such.json"):
        dqanim.load_scene(tmp_path / "no-such.json")
    with pytest.raises(dqanim.Error, match="syntax error"):
        dqanim.load_scene("{ not json")


def test_frames_outside_the_scene_and_outputs_over_inputs_are_refused(source_dir, tmp_path):
    s = dqanim.load_scene(source_dir / HELIX, size=(32, 24))
    with pytest.raises(dqanim.Error, match="frame 120 does not exist"):
        s.render(120)
    with pytest.raises(dqanim.Error, match="frame -1 does not exist"):
        s.poses(frames=[-1])
    copy = tmp_path / "scene.json"
    copy.write_text((source_dir / HELIX).read_text())
    t = dqanim.load_scene(copy, size=(32, 24))
    with pytest.raises(dqanim.Error):
        t.write_frame(0, copy)
    assert copy.read_text() == (source_dir / HELIX).read_text()


def test_two_threads_on_one_scene_get_the_pixels_of_one(gl, source_dir):
    s = dqanim.load_scene(source_dir / "scenes/sclerp_keyframes.json", size=(160, 120))
    alone = [hashlib.sha256(np.asarray(s.render(i)).tobytes()).hexdigest() for i in range(0, 40, 4)]
    results = {}

    def work(name, order):
        results[name] = {i: hashlib.sha256(np.asarray(s.render(i)).tobytes()).hexdigest()
                         for i in order}

    threads = [threading.Thread(target=work, args=("up", range(0, 40, 4))),
               threading.Thread(target=work, args=("down", range(36, -1, -4)))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for name in ("up", "down"):
        assert [results[name][i] for i in range(0, 40, 4)] == alone


def test_images_show_themselves_as_png(gl, source_dir):
    image = dqanim.load_scene(source_dir / HELIX, size=(64, 48)).render(0)
    png = image._repr_png_()
    assert png.startswith(b"\x89PNG")
    tmp = dqanim.Image(image)
    assert tmp.width == 64 and tmp.height == 48 and tmp.channels == 3
    assert image[:, :, 0]._repr_png_() is not None  # a grey channel is still a picture
    assert not isinstance(image.astype(float) - 1, dqanim.Image)  # arithmetic: a plain array


def test_drawing_releases_the_gil(gl, source_dir, ticks_during):
    """A Python thread keeps running while one long draw (a strobe of many poses) is under way."""
    s = dqanim.load_scene(source_dir / "scenes/sclerp_keyframes.json")
    s.strobe(3)  # GL started
    assert ticks_during(lambda: s.strobe(60)) > 100
