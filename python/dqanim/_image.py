"""dqanim.Image: the pictures dqanim draws, as numpy arrays that show themselves in a notebook."""

import os

import numpy as np

from . import _core


class Image(np.ndarray):
    """An (H, W, 3) or (H, W, 4) uint8 array, top row first: a frame, a strobe or a contact sheet.

    It is a numpy array (index it, compare it, hand it to matplotlib or PIL) that a notebook shows
    as a picture (``_repr_png_``). ``save(path)`` writes it as a PNG, atomically.
    """

    def __new__(cls, pixels):
        return np.asarray(pixels).view(cls)

    @property
    def width(self):
        return self.shape[1]

    @property
    def height(self):
        return self.shape[0]

    @property
    def channels(self):
        return 1 if self.ndim == 2 else self.shape[2]

    def _is_picture(self):
        return (self.dtype == np.uint8 and (self.ndim == 2 or
                (self.ndim == 3 and self.shape[2] in (1, 3, 4))) and self.size > 0)

    def to_png(self):
        """The image encoded as PNG bytes."""
        return _core._encode_png(np.asarray(self))

    def save(self, path):
        """Writes the image to ``path`` as a PNG, atomically (a temporary file, then a rename)."""
        _core._write_png(np.asarray(self), os.fspath(path))

    def _repr_png_(self):
        # None for a slice or a float copy that is no picture: the notebook then prints it.
        return self.to_png() if self._is_picture() else None

    def __array_wrap__(self, array, context=None, return_scalar=False):
        # Arithmetic on an image gives a plain array (a float difference is no picture).
        return np.asarray(array)


def read_png(path):
    """A PNG file as an Image (H, W, C) uint8; the resource policy's limits apply."""
    return Image(_core._read_png(os.fspath(path)))


def show(image):
    """Shows an image in a notebook (IPython's display) and returns it as an Image."""
    picture = image if isinstance(image, Image) else Image(image)
    try:
        from IPython.display import display
    except ImportError:  # outside IPython: nothing to show it in
        return picture
    display(picture)
    return picture
