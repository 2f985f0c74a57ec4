"""Python values as the JSON documents dqanim reads: numpy arrays as lists, fractions as "p/q"."""

import fractions
import json
import numbers
import os

import numpy as np

from ._core import Error


def _plain(value):
    """``value`` with numpy arrays, numpy numbers, fractions and DualQuaternions made JSON."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, fractions.Fraction):
        return str(value) if value.denominator != 1 else str(value.numerator)
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, numbers.Real):
        return float(value)
    if hasattr(value, "__array__") and not isinstance(value, str):
        return _plain(np.asarray(value))
    return value


def dumps(document, what):
    """The document as JSON text; a dqanim.Error naming ``what`` for a value JSON cannot hold."""
    try:
        return json.dumps(_plain(document), allow_nan=False)
    except ValueError:
        raise Error(f"{what}: a number that is not finite (NaN or infinity)") from None
    except TypeError as e:
        raise Error(f"{what}: {e}") from None


def is_path(value):
    return isinstance(value, (str, os.PathLike)) and not (
        isinstance(value, str) and value.lstrip().startswith(("{", "[")))


def read_text(path):
    """The text of a document file, with the command line's message for one that cannot be read."""
    try:
        with open(path, encoding="utf-8") as f:
            return f.read()
    except OSError as e:
        raise Error(f"{os.fspath(path)}: cannot be read: {e.strerror}") from None
    except UnicodeDecodeError:
        raise Error(f"{os.fspath(path)}: is not UTF-8 text") from None
