"""dqanim.distributed: one render's frames as tasks on a Dask cluster (Debian's python3-distributed).

    from dask.distributed import Client
    import dqanim.distributed

    client = Client("tcp://scheduler:8786")              # or Client(LocalCluster(...))
    summary = dqanim.distributed.render("scenes/helix_cube.json", "out/helix_cube", client)
    summary["verify"].complete                           # True: every frame, as recorded

Each task renders a contiguous range of frames with the package's own render job
(Scene.render_frames) on a scene the worker process opened once and keeps, GL context included:
the bytes, the manifest and the SHA-256 records are those `dqanim render` writes (the same render
job writes them), and after its first task a worker starts nothing again, so tasks can be small.
The folder must be one every worker sees (a shared file system) and every worker the same dqanim
build. A worker that dies mid-task (killed, out of memory, a crashed GL) loses only that task:
Dask runs it again elsewhere, and the frames the dead worker had written complete are kept (they
are of this render), so the result is the same as if nothing had happened. At the end the folder
is checked as `dqanim verify` does (dqanim.verify) and the check is part of the summary.
"""

import math
import os
import threading
import time
import uuid

from . import _core
from ._documents import dumps, is_path
from ._scene import Scene, _integer, _progress_bar, _size_of, load_scene
from ._verify import verify as _verify

__all__ = ["render"]

# Tasks per worker thread when frames_per_task is not given: enough that a slow worker does not
# hold up the end, few enough that a task's own cost (a Dask round trip, the folder scan of its
# range: milliseconds) stays far below its frames' (docs/scaling.md).
_TASKS_PER_THREAD = 4


class _SceneSource:
    """What a worker needs to open the scene itself (a Scene holds GL and cannot travel): a file's
    absolute path or the scene's JSON text with the folder its relative paths resolve against,
    and the size and samples. Equal sources open the same scene; a worker keeps one per source."""

    def __init__(self, path, text, base_dir, size, samples):
        self.path, self.text, self.base_dir = path, text, base_dir
        self.size, self.samples = size, samples

    def key(self):
        return (self.path, self.text, self.base_dir, self.size, self.samples)

    def open(self):
        source = self.path if self.path is not None else self.text
        return load_scene(source, size=self.size, samples=self.samples, base_dir=self.base_dir)


def _source_of(scene, size, samples):
    if isinstance(scene, Scene):
        if size is not None or samples is not None:
            raise _core.Error("render(): size and samples are the Scene's: give them to "
                              "load_scene()")
        src = scene._source
        path = os.path.abspath(src.path) if src.path is not None else None
        return _SceneSource(path, src.text, os.path.abspath(src.base_dir), scene.size,
                            scene.samples)
    if is_path(scene):
        path, text = os.path.abspath(os.fspath(scene)), None
    elif isinstance(scene, (str, dict)):
        path, text = None, scene if isinstance(scene, str) else dumps(scene, "scene")
    else:
        raise _core.Error(f"render(): scene: expected a dqanim.Scene, a path, a dict or JSON "
                          f"text, got {type(scene).__name__}")
    size = _size_of(size) if size is not None else None
    return _SceneSource(path, text, os.path.abspath("."), size,
                        _integer(samples, "samples") if samples is not None else None)


# The scenes this worker process opened, by their source's key, oldest first (a worker thread
# each may ask). Each holds a GL context and its buffers (hundreds of MB at 1080p), so a worker
# that renders one scene after another keeps only the last few.
_WORKER_SCENES = {}
_WORKER_SCENES_KEPT = 2
_WORKER_SCENES_LOCK = threading.Lock()


def _worker_scene(source):
    with _WORKER_SCENES_LOCK:
        scene = _WORKER_SCENES.pop(source.key(), None)
        if scene is None:
            scene = source.open()
        _WORKER_SCENES[source.key()] = scene  # now the newest
        while len(_WORKER_SCENES) > _WORKER_SCENES_KEPT:
            del _WORKER_SCENES[next(iter(_WORKER_SCENES))]  # a task using it keeps its own
        return scene


def _render_task(source, directory, first, last, resume, force):
    """One task, on a worker: frames first..last into directory; what it did and where."""
    from distributed import get_worker

    scene = _worker_scene(source)
    stats = scene.render_frames(directory, (first, last), resume=resume, force=force,
                                progress=False)
    return {"first": first, "last": last, "worker": get_worker().address, "pid": os.getpid(),
            "rendered": stats["rendered"], "kept": stats["kept"], "wall_s": stats["wall_s"]}


def _task_ranges(count, frames_per_task):
    return [(first, min(first + frames_per_task, count) - 1)
            for first in range(0, count, frames_per_task)]


def render(scene, directory, client, frames_per_task=None, *, size=None, samples=None,
           resume=False, force=False, progress=True, verify=True):
    """Renders every frame of ``scene`` into ``directory`` on the Dask cluster of ``client``:
    the files `dqanim render SCENE -o DIRECTORY` writes, byte for byte.

    scene: a dqanim.Scene, a scene file's path, a dict of the scene format or its JSON text
        (relative mesh paths of a dict or text resolve against the current directory).
    directory: a folder every worker sees (made absolute here).
    frames_per_task: frames in one task (default: the frames over 4 tasks per worker thread).
    size, samples: as load_scene's (not with a Scene: it has its own).
    resume, force: as Scene.render_frames' (--resume, --force) in every task. Without either,
        frames already there of this same render are kept, so a call after a failure renders
        only what is missing.
    progress: a tqdm bar (True, when tqdm is installed), a callable(done, total), or False;
        it advances as tasks finish.
    verify: check the folder at the end (dqanim.verify, no GL) and put the check in the summary.
    Returns a dict: frames (of the render), rendered and kept (summed over the tasks), tasks,
    frames_per_task, seconds (wall, here), frames_per_second (rendered / seconds), workers
    ({worker address: frames its tasks covered}), verify (a dqanim.RenderCheck, or None).
    Raises what a task raised (dqanim.Error for a folder of another render, say); the other
    tasks are cancelled then.
    """
    started = time.monotonic()
    source = _source_of(scene, size, samples)
    here = scene if isinstance(scene, Scene) else source.open()  # the frame count, the check
    directory = os.path.abspath(os.fspath(directory))
    count = here.frame_count
    if frames_per_task is None:
        threads = max(1, sum(client.nthreads().values()))
        frames_per_task = max(1, math.ceil(count / (_TASKS_PER_THREAD * threads)))
    frames_per_task = _integer(frames_per_task, "frames_per_task")
    if frames_per_task < 1:
        raise _core.Error(f"frames_per_task: expected 1 or more, got {frames_per_task}")
    ranges = _task_ranges(count, frames_per_task)
    run = uuid.uuid4().hex[:8]
    futures = [client.submit(_render_task, source, directory, first, last, bool(resume),
                             bool(force), key=f"dqanim-render-{first}-{last}-{run}", pure=False)
               for first, last in ranges]
    results = _gather(client, futures, count, progress)
    seconds = time.monotonic() - started
    workers = {}
    for r in results:
        workers[r["worker"]] = workers.get(r["worker"], 0) + r["last"] - r["first"] + 1
    rendered = sum(r["rendered"] for r in results)
    return {
        "frames": count, "rendered": rendered, "kept": sum(r["kept"] for r in results),
        "tasks": len(ranges), "frames_per_task": frames_per_task, "seconds": seconds,
        "frames_per_second": rendered / seconds if seconds > 0 else 0.0, "workers": workers,
        "verify": _verify(directory, here) if verify else None,
    }


def _gather(client, futures, total, progress):
    """The tasks' results as they finish, the progress advanced by each one's frames; the first
    task that fails cancels the others and its exception is raised."""
    from distributed import as_completed

    callback, bar = _progress_bar(progress)
    results, done = [], 0
    try:
        for future in as_completed(futures):
            result = future.result()
            results.append(result)
            done += result["last"] - result["first"] + 1
            if callback is not None:
                callback(done, total)
    except BaseException:
        client.cancel(futures)
        raise
    finally:
        if bar is not None:
            bar.close()
    return results
