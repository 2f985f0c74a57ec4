"""dqanim: rigid-body kinematics with dual quaternions, motion polynomials and an offscreen
renderer, from Python.

Conventions, as everywhere in dqanim (docs/conventions.md): a pose is 8 numbers
[w, x, y, z, dw, dx, dy, dz], the unit dual quaternion Q = R + ε/2·T·R of v ↦ R v + t (Hamilton
product, scalar-first quaternions); points map by Q(1 + εv)Q̄; applying A then B is B * A.

    >>> import dqanim
    >>> a = dqanim.DualQuaternion.identity()
    >>> b = dqanim.DualQuaternion.from_rotation_translation([0, 0, 0, 1], [2, 0, 0])
    >>> dqanim.sclerp(a, b, [0, 0.5, 1]).shape        # the screw motion from a to b
    (3, 8)
    >>> scene = dqanim.load_scene("scenes/helix_cube.json")
    >>> scene.render(0)                                 # the pixels `dqanim render` writes

Nothing here imports a GL library, scipy or matplotlib: GL starts on the first render.
See docs/python.md.
"""

from ._core import (
    DualQuaternion,
    Error,
    KeyframeTrack,
    Motion,
    NotGenericError,
    RenderCheck,
    RenderError,
    __version__,
    helix,
    normalize,
    sclerp,
    slerp,
)
from ._diff import diff
from ._image import Image, read_png, show
from ._mechanism import design, factor
from ._scene import Scene, load_scene
from ._verify import verify

for _exported in (DualQuaternion, Error, KeyframeTrack, Motion, NotGenericError, RenderCheck,
                  RenderError):
    _exported.__module__ = "dqanim"
del _exported

__all__ = [
    "DualQuaternion", "Error", "Image", "KeyframeTrack", "Motion", "NotGenericError",
    "RenderCheck", "RenderError", "Scene", "design", "diff", "factor", "helix", "load_scene",
    "normalize", "read_png", "sclerp", "show", "slerp", "verify",
]
