"""dqanim.distributed.render on a Dask LocalCluster of two worker processes: the folder is the one
`dqanim render` writes in one process, byte for byte, and it verifies; a worker killed while its
task is half done has the task redone, the frames it wrote kept, and the result is the same."""

import os
import pathlib
import signal
import threading
import time

import pytest

import dqanim

distributed = pytest.importorskip("distributed",
                                  reason="Dask's distributed is not installed (Debian "
                                         "python3-distributed)")
import dqanim.distributed  # noqa: E402

# Debian's Dask on its tornado: a warning of theirs, not of the code under test.
pytestmark = pytest.mark.filterwarnings("ignore:make_current is deprecated:DeprecationWarning")

SCENE = "tests/cluster/helix_48.json"  # 48 frames of 160x120
FRAMES = 48


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       host="127.0.0.1", dashboard_address=None)
    client = distributed.Client(cluster)
    yield client
    client.close()
    cluster.close()


@pytest.fixture(scope="module")
def single_process(cli, tmp_path_factory):
    """The frames and manifest of `dqanim render` in one process (one renderer)."""
    out = tmp_path_factory.mktemp("single")
    cli("render", SCENE, "-o", out, "-j", "1", "-q")
    return out


def assert_same_render(actual, expected):
    names = sorted(p.name for p in expected.glob("frame_*.png"))
    assert len(names) == FRAMES
    assert sorted(p.name for p in actual.glob("frame_*.png")) == names
    differ = [n for n in names if (actual / n).read_bytes() != (expected / n).read_bytes()]
    assert differ == [], "frames differ from the single-process render"
    assert (actual / ".dqanim-render").read_bytes() == (expected / ".dqanim-render").read_bytes()


def test_render_on_two_workers_is_the_single_process_render(gl, client, single_process,
                                                            tmp_path, source_dir):
    seen = []
    summary = dqanim.distributed.render(source_dir / SCENE, tmp_path / "dask", client,
                                        frames_per_task=6,
                                        progress=lambda done, total: seen.append((done, total)))
    assert summary["frames"] == FRAMES and summary["rendered"] == FRAMES
    assert summary["tasks"] == 8 and summary["frames_per_task"] == 6
    assert summary["kept"] == 0 and summary["seconds"] > 0
    # Both workers drew (the scheduler hands each an idle worker's share), every frame once.
    assert len(summary["workers"]) == 2 and sum(summary["workers"].values()) == FRAMES
    assert summary["verify"].complete and summary["verify"].recorded == FRAMES
    assert seen[-1] == (FRAMES, FRAMES) and [d for d, _ in seen] == sorted(d for d, _ in seen)
    assert_same_render(tmp_path / "dask", single_process)
    # Again: every frame is kept, none drawn (as `dqanim render` again).
    again = dqanim.distributed.render(dqanim.load_scene(source_dir / SCENE), tmp_path / "dask",
                                      client, progress=False)
    assert again["rendered"] == 0 and again["kept"] == FRAMES


class KillDuringTask(distributed.WorkerPlugin):
    """Kills its worker process (SIGKILL) once, as soon as the task whose key starts with
    `key_prefix` has written one frame of `frames`; `marker` records the kill."""

    name = "dqanim-kill-during-task"

    def __init__(self, key_prefix, directory, frames, marker):
        self.key_prefix, self.directory, self.frames, self.marker = (
            key_prefix, directory, frames, marker)

    def transition(self, key, start, finish, **kwargs):
        if finish == "executing" and str(key).startswith(self.key_prefix):
            threading.Thread(target=self._kill_after_a_frame, daemon=True).start()

    def _kill_after_a_frame(self):
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            written = [i for i in self.frames
                       if (self.directory / f"frame_{i:04d}.png").exists()]
            if written:
                break
            time.sleep(0.002)
        try:
            fd = os.open(self.marker, os.O_WRONLY | os.O_CREAT | os.O_EXCL)
        except FileExistsError:
            return  # killed once already: this is the task run again
        os.write(fd, f"{os.getpid()} {len(written)}".encode())
        os.close(fd)
        os.kill(os.getpid(), signal.SIGKILL)


def test_a_worker_killed_mid_task_has_its_task_redone(gl, client, single_process, tmp_path,
                                                      source_dir):
    out, marker = tmp_path / "dask", tmp_path / "killed"
    pids_before = set(client.run(os.getpid).values())
    client.register_worker_plugin(
        KillDuringTask("dqanim-render-24-35-", out, range(24, 36), str(marker)))
    try:
        summary = dqanim.distributed.render(source_dir / SCENE, out, client, frames_per_task=12,
                                            progress=False)
    finally:
        client.unregister_worker_plugin(KillDuringTask.name)
    killed_pid, written = map(int, marker.read_text().split())
    assert killed_pid in pids_before
    assert 0 < written < 12, "the worker was not killed half way through its task"
    # The task ran again on a live worker, kept the frames the dead one had written complete.
    assert summary["verify"].complete and summary["verify"].recorded == FRAMES
    assert summary["kept"] >= written and summary["rendered"] + summary["kept"] == FRAMES
    assert sum(summary["workers"].values()) == FRAMES
    assert_same_render(out, single_process)
    client.wait_for_workers(2, timeout=60)  # the nanny restarted the killed one
    assert killed_pid not in set(client.run(os.getpid).values())


def test_bad_arguments_raise_before_any_task(client, tmp_path, source_dir):
    with pytest.raises(dqanim.Error, match="frames_per_task: expected 1 or more"):
        dqanim.distributed.render(source_dir / SCENE, tmp_path, client, frames_per_task=0)
    with pytest.raises(dqanim.Error, match="size and samples are the Scene's"):
        dqanim.distributed.render(dqanim.load_scene(source_dir / SCENE), tmp_path, client,
                                  size=(64, 48))
    with pytest.raises(dqanim.Error, match="expected a dqanim.Scene, a path"):
        dqanim.distributed.render(42, tmp_path, client)


def test_a_folder_of_another_render_is_refused_by_the_tasks(gl, client, cli, tmp_path,
                                                            source_dir):
    cli("render", SCENE, "-o", tmp_path, "--size", "64x48", "--frames", "0:1", "-q")
    with pytest.raises(dqanim.Error, match="the size was 64x48, now 160x120"):
        dqanim.distributed.render(source_dir / SCENE, tmp_path, client, progress=False)
    assert not (tmp_path / "frame_0002.png").exists()
