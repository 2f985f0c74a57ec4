"""dqanim.verify: whether a folder holds a whole render, after shards or a lost task (what
`dqanim verify DIR [SCENE] [--sample K]` reports; preview/render_check.hpp)."""

import os

from . import _core
from ._documents import is_path
from ._scene import Scene, _integer, load_scene


def verify(directory, scene=None, sample=0, *, png="fast"):
    """Checks that ``directory`` holds every frame of the render its manifest names, each with the
    bytes that were written (the SHA-256 every render job records; no GL, 10^4 frames in under a
    second). Returns a dqanim.RenderCheck: complete, frames, missing, damaged, foreign, to_redo,
    redo_frames, recorded, unrecorded, sampled, difference, identity.

    scene: a dqanim.Scene (its size and samples) or a scene file's path: the manifest must then be
        that scene's and those options' render, else every frame is foreign (`difference` says
        how they differ).
    sample: also draw this many frames spread over the sequence again and compare their bytes
        (needs the scene and GL): what no record can show, e.g. frames of a build whose GL gives
        other pixels.
    png: the PNG compressor the render used, "fast" (the default, and render_frames') or "small".
    Raises dqanim.Error for a folder dqanim did not render into, a bad scene or option.
    To redo what is missing: ``scene.render_frames(directory, (r[0], r[-1]), resume=True)`` with
    ``r = check.to_redo`` (the command line's `--resume --frames A:B`).
    """
    sample = _integer(sample, "sample")
    if scene is None:
        if sample:
            raise _core.Error("verify(): sample renders frames again: it needs the scene")
        return _core._check_render(os.fspath(directory))
    if not isinstance(scene, Scene):
        if not is_path(scene):
            raise _core.Error(f"verify(): scene: expected a dqanim.Scene or a scene file's path, "
                              f"got {type(scene).__name__}")
        scene = load_scene(scene)
    return scene._core.verify(os.fspath(directory), png, sample)
