"""dqanim.Scene: a scene file opened once, its poses as arrays and its pictures drawn on a warm
renderer (the C++ front door, preview::SceneRenderer)."""

import operator
import os
import threading

from . import _core
from ._documents import dumps, is_path
from ._image import Image

try:
    from . import _config
except ImportError:  # a package assembled without its configuration: meshes load in-process
    _config = None


def _mesh_helper():
    """The `dqanim` executable that imports mesh files in a child process under limits, as the
    command line does (so that no mesh file can crash the interpreter); "" when there is none."""
    path = os.environ.get("DQANIM_EXECUTABLE") or getattr(_config, "DQANIM_EXECUTABLE", "")
    return path if path and os.access(path, os.X_OK) else ""


def _integer(value, name):
    """``value`` as an int (anything with __index__: int, numpy integers), else a dqanim.Error."""
    try:
        return operator.index(value)
    except TypeError:
        raise _core.Error(f"{name}: expected a whole number, got {value!r}") from None


def _size_of(size):
    if size is None:
        return 0, 0
    try:
        width, height = size
    except (TypeError, ValueError):
        raise _core.Error(f"size: expected (width, height), got {size!r}") from None
    return _integer(width, "size"), _integer(height, "size")


class _Source:
    """Where a scene came from, to open it again at another size."""

    def __init__(self, path=None, text=None, base_dir=".", name="scene"):
        self.path, self.text, self.base_dir, self.name = path, text, base_dir, name

    def open(self, width=0, height=0, samples=0):
        options = _core._OpenOptions()
        options.width, options.height, options.samples = width, height, samples
        options.mesh_helper = _mesh_helper()
        if self.path is not None:
            return _core._Scene.open_path(self.path, options)
        return _core._Scene.open_json(self.text, self.base_dir, self.name, options)


def load_scene(source, *, size=None, samples=None, base_dir=None):
    """Opens a scene: a scene file's path, a dict of the scene format, or its JSON text.

    size: (width, height) instead of the scene's "output" size; samples: 1 or 4.
    base_dir: where relative mesh and trajectory paths of a dict or text resolve (default: the
        current directory; a file's paths resolve against its folder).
    Raises dqanim.Error with the command line's message (file, JSON pointer, did-you-mean).
    """
    if is_path(source):
        src = _Source(path=os.fspath(source), name=os.fspath(source))
    elif isinstance(source, (str, dict)):
        text = source if isinstance(source, str) else dumps(source, "scene")
        src = _Source(text=text, base_dir=os.fspath(base_dir or "."), name="scene")
    else:
        raise _core.Error(f"load_scene(): expected a path, a dict or JSON text, got "
                          f"{type(source).__name__}")
    width, height = _size_of(size)
    return Scene(src, src.open(width, height, _integer(samples or 0, "samples")))


def _frame_range(frames, count):
    """(first, last) of a render's frames: None (all), N, range(a, b), (first, last) or "A:B"."""
    if frames is None:
        return None
    if hasattr(frames, "__index__"):
        return operator.index(frames), operator.index(frames)
    if isinstance(frames, range):
        if frames.step != 1 or len(frames) == 0:
            raise _core.Error(f"frames: expected a non-empty range with step 1, got {frames!r}")
        return frames.start, frames.stop - 1
    if isinstance(frames, str):
        first, sep, last = frames.partition(":")
        try:
            if not sep:
                return int(first), int(first)
            return (int(first) if first else 0), (int(last) if last else count - 1)
        except ValueError:
            raise _core.Error(f"frames: expected \"A:B\", \"A:\", \":B\" or \"N\", "
                              f"got {frames!r}") from None
    try:
        first, last = frames
        return operator.index(first), operator.index(last)
    except (TypeError, ValueError):
        raise _core.Error(f"frames: expected None, N, range(a, b), (first, last) or \"A:B\", "
                          f"got {frames!r}") from None


def _progress_bar(progress):
    """The progress callback of render_frames: tqdm's bar when progress is True and tqdm is
    installed, the caller's callable (done, total), or None."""
    if callable(progress):
        return progress, None
    if not progress:
        return None, None
    try:
        from tqdm.auto import tqdm
    except ImportError:
        return None, None
    bar = tqdm(unit="frame", desc="dqanim render")

    def update(done, total):
        if bar.total != total:
            bar.total = total
            bar.refresh()
        bar.update(done - bar.n)

    return update, bar


class Scene:
    """A scene opened once (dqanim.load_scene): its bodies, frames and poses, and its pictures.

    Every picture is exactly what `dqanim render` / `strobe` write for the scene (labels, shadows,
    trails, ghosts included). GL starts on the first picture and stays warm for the session.
    Thread-safe: two threads may share a Scene; drawing takes turns and gives the pixels one
    thread would. The GIL is released while drawing.
    """

    def __init__(self, source, core):
        self._source = source
        self._core = core
        self._sizes = {core.size: core}
        self._lock = threading.Lock()

    def __repr__(self):
        w, h = self.size
        bodies, frames = len(self.body_names), self.frame_count
        return (f"<dqanim.Scene {self.name!r}: {bodies} bod{'y' if bodies == 1 else 'ies'}, "
                f"{frames} frame{'' if frames == 1 else 's'}, {w}x{h}>")

    @property
    def name(self):
        """The name messages start with (the path as given, or "scene")."""
        return self._core.name

    @property
    def body_names(self):
        """The bodies' names in the scene's order (the B axis of poses())."""
        return self._core.body_names

    @property
    def frame_count(self):
        """The number of frames N of the scene's "output"."""
        return self._core.frame_count

    @property
    def size(self):
        """(width, height) in pixels."""
        return self._core.size

    @property
    def samples(self):
        return self._core.samples

    @property
    def time_range(self):
        """(start, end) of the scene's time."""
        return self._core.time_range

    @property
    def warnings(self):
        """The parser's warnings (e.g. a quaternion normalized)."""
        return self._core.warnings

    def times(self):
        """The scene time of every frame, shape (N,): frame i at start + i·(end − start)/(N − 1)."""
        return self._core.times()

    def poses(self, frames=None, times=None):
        """Every body's world pose world_T_body, shape (F, B, 8): at the given frame numbers, at
        the given scene times, or at every frame. What `dqanim poses` prints."""
        return self._core.poses(frames, times)

    def _at_size(self, size):
        if size is None:
            return self._core
        key = _size_of(size)
        with self._lock:
            core = self._sizes.get(key)
            if core is None:
                core = self._source.open(key[0], key[1], self._core.samples)
                self._sizes[key] = core
        return core

    def render(self, frame, size=None):
        """Frame ``frame`` as an Image (H, W, 3) uint8: exactly the pixels `dqanim render` writes
        for it. size: (width, height) to draw at instead of the scene's (a renderer of that size
        is kept for the next call)."""
        return Image(self._at_size(size).frame(frame))

    def write_frame(self, frame, path):
        """Writes frame ``frame`` to ``path``: the bytes of `dqanim render`'s frame file."""
        self._core.write_frame(frame, os.fspath(path))

    def render_frames(self, directory, frames=None, *, resume=False, force=False, progress=True):
        """The render job of `dqanim render -o DIRECTORY`: DIRECTORY/frame_0000.png, … and the
        render manifest, the same bytes as the command's, on a pool of renderers.

        frames: None (all), N, range(a, b), (first, last) or "A:B" (as --frames).
        resume: keep the complete frames there and draw the rest (--resume); force: replace
            frames of another render (--force). Frames of this same render are kept anyway.
        progress: a tqdm bar when tqdm is installed (True), a callable(done, total), or False.
        Returns the job's figures: rendered, kept, written, wall_s, bytes, renderers, …
        Ctrl-C stops it between frames; the frames written are complete.
        """
        callback, bar = _progress_bar(progress)
        try:
            return self._core.render_frames(os.fspath(directory),
                                            _frame_range(frames, self.frame_count),
                                            bool(resume), bool(force), callback)
        finally:
            if bar is not None:
                bar.close()

    def strobe(self, n=7):
        """One still with n evenly spaced poses of every body: what `dqanim strobe -n N` writes."""
        return Image(self._core.strobe(_integer(n, "n")))

    def sheet(self, columns, rows, tile_size=None):
        """A contact sheet of columns × rows frames: what `dqanim strobe --sheet CxR` writes.
        tile_size: (width, height) of a tile (default: the scene's, made smaller so that the sheet
        is at most 1920 pixels wide)."""
        tw, th = _size_of(tile_size)
        return Image(self._core.sheet(_integer(columns, "columns"), _integer(rows, "rows"), tw, th))

    def export_gltf(self, path):
        """Writes the scene as glTF 2.0, atomically (.glb binary, .gltf JSON with the buffer
        embedded): what `dqanim export` writes."""
        self._core.export_gltf(os.fspath(path))
