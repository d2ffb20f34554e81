"""The arguments of rotkit.Rotation's methods as the batch engine takes them (scipy's shapes
and checks turned into C-contiguous float64 rows), and the batch engine's refusals turned into
exceptions naming the argument, with the C++ library's messages.

Conventions: docs/CONVENTIONS.md §5a (arrays) and §6 (bad input).
"""
import operator

import numpy as np

from . import _core, _rotkit
from ._core import check, threads

_ORDER = "xyzw"
# (x, y, z, w) -> (x, y, z, −w): the inverse rotation as scipy writes it; one broadcast
# product (an in-place `q[:, 3] *= -1` on the strided column costs ~10x more for one element).
_NEGATE_W = np.array([1.0, 1.0, 1.0, -1.0])
# RotationMatrix::from_drifted's default (drift_tolerance<double>(), tolerances.hpp): the largest
# max|MᵀM − I| from_matrix takes for rounding drift and projects onto the nearest rotation.
DRIFT_TOLERANCE = _rotkit.drift_tolerance
_LOCK_WARNING = ("Gimbal lock detected. Setting third angle to zero since it is not possible to uniquely "
                 "determine all angles.")


def _quat_format(scalar_first):
    """The conversion engine's name of the quaternion order given to from_quat."""
    return "quat-wxyz" if scalar_first else "quat-xyzw"


def _rows(x, width):
    """x as an (n, width) view without copying when it is C-contiguous float64 already."""
    return np.ascontiguousarray(x, dtype=np.float64).reshape(-1, width)


def _parse_euler_sequence(seq, allow_short):
    """(sequence for the batch engine, number of given axes). With allow_short, a 1- or 2-axis
    sequence (scipy's from_euler accepts them) stands for the 3-axis one whose extra angles are
    zero (EulerSequence::padded, euler.hpp); a malformed one raises InvalidEulerSequence with the
    library's message about `seq` as given."""
    if not isinstance(seq, str):
        raise TypeError(f"seq must be a str such as 'ZYX' or 'xyz', got {type(seq).__name__}")
    if allow_short:
        return _rotkit.padded_euler_sequence(seq), len(seq)
    _rotkit.check_sequence(seq)  # raises InvalidEulerSequence with the library's message
    return seq, 3


def _davenport_order(order):
    """True for intrinsic (moving axes), False for extrinsic (fixed axes), as scipy spells them."""
    if order in ("i", "intrinsic"):
        return True
    if order in ("e", "extrinsic"):
        return False
    raise ValueError(f"order should be 'e'/'extrinsic' or 'i'/'intrinsic', got {order!r}")


def _angles_rows(angles, num):
    """(rows (N, 3) of float64 angles, single) from angles shaped as scipy's from_euler and
    from_davenport take them for `num` axes (a float or (N,) for one axis, (num,) or (N, num)
    otherwise), with zero angles for the axes beyond `num`."""
    a = np.asarray(angles, dtype=np.float64)
    single = False
    if num == 1:
        if a.ndim == 0:
            a, single = a.reshape(1, 1), True
        elif a.ndim == 1:
            a = a[:, None]
        elif a.ndim == 2 and a.shape[-1] != 1:
            raise ValueError(f"Expected `angles` parameter to have shape (N, 1), got {a.shape}.")
        elif a.ndim > 2:
            raise ValueError("Expected float, 1D array, or 2D array for parameter `angles` corresponding "
                             f"to `seq`, got shape {a.shape}.")
    else:
        if a.ndim not in (1, 2) or a.shape[-1] != num:
            raise ValueError("Expected `angles` to be at most 2-dimensional with width equal to number of "
                             f"axes specified, got {a.shape} for shape")
        if a.ndim == 1:
            a, single = a[None, :], True
    if num < 3:
        padded = np.zeros((a.shape[0], 3))
        padded[:, :num] = a
        a = padded
    return a, single


# The most rotations an (n, 4) float64 array can hold in the address space (numpy's limit on
# its byte size); more are refused before any allocation.
_MAX_ROTATIONS = np.iinfo(np.intp).max // 32


def _count(num, name):
    """num as a number of rotations, as numpy's size= (and so scipy's random) takes it: an int
    or numpy integer >= 0; a bool, float, str or sequence raises TypeError."""
    if isinstance(num, (bool, np.bool_)):
        raise TypeError(f"{name} must be an integer number of rotations (or None), got the bool {num}")
    try:
        n = operator.index(num)
    except TypeError:
        raise TypeError(f"{name} must be an integer number of rotations (or None), got {type(num).__name__} "
                        f"{num!r}") from None
    if n < 0:
        raise ValueError(f"negative dimensions are not allowed: {name} = {n} (a number of rotations >= 0)")
    if n > _MAX_ROTATIONS:
        raise ValueError(f"Maximum allowed dimension exceeded: {name} = {n} rotations would take more bytes than "
                         f"the address space holds (at most {_MAX_ROTATIONS})")
    return n


def _raise_refused_operand(res, operands):
    """Raises for the first element a batch call on several quaternion operands refused, naming
    the operand that holds the refused quaternion, its index and the library's message (with
    the measured norm). operands: (label, (n, 4) xyzw array) in the order the call reads them;
    an operand of one row is broadcast to every element, as in * and apply."""
    first, invalid = res[5], res[3]
    more = f" ({invalid} of the elements are refused)" if invalid > 1 else ""
    for label, q in operands:
        i = first if q.shape[0] > 1 else 0
        status, _, message = _rotkit.element_message("quat-xyzw", np.ascontiguousarray(q[i]), False)
        if status != _core.OK:
            raise _core.EXCEPTION_OF_STATUS[status](f"quat[{i}] of {label}: {message}{more}")
    _core.raise_first_invalid(res, operands[0][1], "quat-xyzw", "quat")


def _raise_davenport_error(res, axes, intrinsic, rows, what):
    """Raises, naming what[index], the library's exception (type and message: those of
    davenport_to_quaternion, davenport.hpp) for the first element batch::davenport_to_quat refused
    (`axes` (3, 3) and `intrinsic` as given to it, `rows` its (n, 3) angles)."""
    first, invalid = res[5], res[3]
    more = f" ({invalid} of the elements are refused)" if invalid > 1 else ""
    try:
        _rotkit.davenport_message(axes, intrinsic, np.ascontiguousarray(rows[first]))
    except _core.InvalidInput as e:
        raise type(e)(f"{what}[{first}]: {e}{more}") from None
    raise AssertionError(f"{what}[{first}] was refused by the batch call but not by the scalar API")


def _require_unit(q, label):
    """Raises, naming `label`, for the first quaternion of q ((n, 4) xyzw) that is not of unit
    norm within the library's tolerance (a Rotation made with normalize=False)."""
    res = _rotkit.magnitude(q, _ORDER, False, threads(), False)
    if res[3]:
        _raise_refused_operand(res, [(label, q)])


def _drifted_matrices(rows, tol, what):
    """RotationMatrix::from_drifted of each row-major matrix of rows ((n, 9) float64) at `tol`: a
    rotation as it is, a matrix whose defect is drift (within `tol`) its nearest rotation;
    raises (naming what[index]) NonFiniteInput for NaN/Inf, else NotARotation with the library's
    message, for the first other one."""
    t = float(tol)
    if not t >= 0:
        raise ValueError(f"tol must be a number >= 0 (the largest max|MᵀM − I| taken for drift), got {tol!r}")
    rows = np.ascontiguousarray(rows, dtype=np.float64)
    fixed, bad, message = _rotkit.RotationBase._from_drifted(rows, t)
    if bad >= 0:
        # NaN/Inf: the conversion engine's message naming the entry (as from_matrix gives it)
        status, _, text = _rotkit.element_message("matrix", np.ascontiguousarray(rows[bad]), False)
        if status == _core.STATUS_CODES["non_finite"]:
            raise _core.NonFiniteInput(f"{what}[{bad}]: {text}")
        raise _core.NotARotation(f"{what}[{bad}]: {message}")
    return fixed


def _matrix_rows_to_quat(rows):
    """The quaternions (n, 4) xyzw of the row-major matrices rows ((n, 9)) as scipy's from_matrix
    takes them: rotations (within rotkit.native.ORTHONORMALITY_TOLERANCE) as they are, matrices
    whose defect is drift (up to DRIFT_TOLERANCE) projected onto their nearest rotation,
    anything else refused with the library's message for the first such matrix."""
    res = _rotkit.matrix_to_quat(rows, _ORDER, threads(), True)
    if not res[3]:
        return res[0]
    status = res[1]
    refused = np.flatnonzero(status != _core.OK)
    drift = status[refused] == _core.STATUS_CODES["not_a_rotation"]  # not orthonormal: maybe drift
    not_orthonormal = refused[drift]
    other = refused[~drift]  # NaN/Inf, reflections: the strict message
    stop = other[0] if other.size else rows.shape[0]
    candidates = not_orthonormal[not_orthonormal < stop]
    fixed, bad, message = _rotkit.RotationBase._from_drifted(np.ascontiguousarray(rows[candidates]),
                                                             DRIFT_TOLERANCE)
    if bad >= 0:
        raise _core.NotARotation(f"matrix[{candidates[bad]}]: {message}")
    if other.size:
        _core.raise_first_invalid((None, None, None, refused.size, None, int(other[0])), rows, "matrix", "matrix")
    repaired = rows.copy()
    repaired[candidates] = fixed
    return check(_rotkit.matrix_to_quat(repaired, _ORDER, threads(), False), repaired, "matrix", "matrix")
