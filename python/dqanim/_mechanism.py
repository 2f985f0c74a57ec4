"""dqanim.factor and dqanim.design: the jobs of `dqanim factor` and `dqanim design`."""

import json
import os

from . import _core
from ._documents import dumps, is_path, read_text


def _document(value, key, what):
    """(JSON text, name for messages) of a path, a JSON text, a document dict or ``value`` alone
    as the document's ``key``."""
    if is_path(value):
        return read_text(value), os.fspath(value)
    if isinstance(value, str):
        return value, what
    if isinstance(value, dict):
        return dumps(value, what), what
    return dumps({key: value}, what), what


def factor(coefficients, order=None, limit=None, exact=False):
    """Every factorization P = (t − H_1)⋯(t − H_n) of a motion polynomial into rotations
    (thesis Theorem 6.23): the dict `dqanim factor --format json` prints.

    coefficients: the ascending coefficients C_0 … C_n, shape (n+1, 8) (each [w, x, y, z, dw, dx,
        dy, dz]; numbers, fractions.Fraction or exact strings like "-3/7"), or a factor input
        document (a dict {"coefficients": …} or {"factors": …}, its JSON text, or a file path).
    order: only the factorization for this order (0-based indices into "quadratic_factors").
    limit: at most this many factorizations (default: all n! up to n = 7, else the first 5040).
    exact: also factor in exact rational arithmetic (the key "exact", numbers as "p/q" strings).

    Keys: degree, monic, norm_polynomial, quadratic_factors, generic, factorizations (order,
    factors H_1 … H_n, backward_error, …), ordering_count, warnings, … (docs/motion-polynomials.md).
    Raises dqanim.Error for input that is no motion polynomial (the message names the JSON
    location) and dqanim.NotGenericError for one with no finite set of factorizations.
    """
    text, name = _document(coefficients, "coefficients", "factor()")
    if order is not None:
        order = [int(i) for i in order]
    text = _core._factor_json(text, name, order, None if limit is None else int(limit),
                              bool(exact))
    return json.loads(text)


def _design_poses(poses):
    """A list of poses in the design input's forms: rows of 8 numbers and DualQuaternions become
    {"dual_quaternion": [...]}; dicts (translation/rotation, matrix4) are kept."""
    out = []
    for pose in poses:
        if isinstance(pose, dict):
            out.append(pose)
        else:
            out.append({"dual_quaternion": pose})
    return out


def design(poses, parameters=None, exact=False, free_parameter=None):
    """The motion polynomial through three or four poses and its Bennett or 6R linkage: the dict
    `dqanim design --format json` prints.

    poses: three poses (a quadratic motion, Brunnthaler–Schröcker–Husty) or four (a cubic,
        Hegedüs–Schicho–Schröcker): rows of 8 numbers (shape (3, 8) or (4, 8)), DualQuaternions or
        dicts of the scene's pose forms; or a design input document (dict, JSON text, file path).
    parameters: the parameter t of each pose (None for t = ∞); the defaults otherwise.
    exact: also design in exact rational arithmetic where the poses are rational.
    free_parameter: μ of a cubic through four poses.

    Keys: polynomial (ascending coefficients: the input of dqanim.factor), parameters,
    factorizations, linkage (kind, configuration, joint_axes, denavit_hartenberg),
    free_parameter, warnings.
    """
    if is_path(poses) or isinstance(poses, (str, dict)):
        text, name = _document(poses, "poses", "design()")
    else:
        document = {"poses": _design_poses(poses)}
        if parameters is not None:
            document["parameters"] = list(parameters)
        if free_parameter is not None:
            document["free_parameter"] = free_parameter
        text, name = dumps(document, "design()"), "design()"
    return json.loads(_core._design_json(text, name, bool(exact)))
