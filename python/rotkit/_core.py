"""Shared plumbing of the Python layer: threads, array preparation, and turning the batch
engine's per-element report into an exception carrying the C++ library's message.

Conventions: docs/CONVENTIONS.md §5a (arrays) and §6 (bad input).
"""
import os

import numpy as np

from . import _rotkit

InvalidInput = _rotkit.InvalidInput
NotARotation = _rotkit.NotARotation
InvalidQuaternion = _rotkit.InvalidQuaternion
InvalidEulerSequence = _rotkit.InvalidEulerSequence
NonFiniteInput = _rotkit.NonFiniteInput
SingularConfiguration = _rotkit.SingularConfiguration

# Status codes (rotkit::ConversionStatus, conversion.hpp) the batch engine reports per element,
# as the library names them: code -> name ("ok", "non_finite", "not_a_rotation", ...), name ->
# code, and the exception class of each refusal status (decided in C++, python/src/rules.cpp).
STATUS_NAMES = dict(_rotkit.status_names)
STATUS_CODES = dict(_rotkit.status_codes)
OK = STATUS_CODES["ok"]
EXCEPTION_OF_STATUS = dict(_rotkit.exception_of_status)


def _threads_from_env():
    try:
        return _rotkit.check_threads(int(os.environ.get("ROTKIT_THREADS", "1")))
    except ValueError:
        return 1


_threads = _threads_from_env()


def set_threads(n):
    """Threads of the batch engine for every later call: 1 (the default, or the environment
    variable ROTKIT_THREADS) runs on the calling thread, 0 uses every hardware thread. Batches
    below 16384 elements per thread use fewer. Results never depend on it. n is an integer
    from 0 to 2^32 − 1: anything else raises at once (TypeError for a non-integer or a bool,
    InvalidInput, a ValueError, out of that range), as every call taking threads checks it."""
    global _threads
    _threads = _rotkit.check_threads(n)


def get_threads():
    """The number of threads set by set_threads (0 = every hardware thread)."""
    return _threads


def threads():
    return _threads


def deg2rad(x):
    """Degrees to radians by numpy's (and so scipy's) rule, x · (π/180 rounded to double), as the
    library computes it (batch::deg_to_rad_by_double_factor): np.deg2rad's bits, for float64 x
    of any shape (a numpy float64 for a scalar)."""
    out = _rotkit.deg_to_rad_by_double_factor(np.asarray(x, dtype=np.float64), _threads)
    return out[()] if out.ndim == 0 else out


def rad2deg(x):
    """Radians to degrees by numpy's rule, x · (180/π rounded to double)
    (batch::rad_to_deg_by_double_factor): np.rad2deg's bits, as deg2rad."""
    out = _rotkit.rad_to_deg_by_double_factor(np.asarray(x, dtype=np.float64), _threads)
    return out[()] if out.ndim == 0 else out


def raise_first_invalid(result, values, representation, what, normalize=False):
    """Raises for the first element the batch engine refused, with the conversion engine's
    message (the same text the CLI prints) and rotkit's exception type for its status."""
    _, _, _, invalid, _, first = result
    if invalid == 0:
        return
    width = {"quat-xyzw": 4, "quat-wxyz": 4, "matrix": 9, "rotvec": 3}.get(representation, 3)
    element = np.ascontiguousarray(np.asarray(values, dtype=np.float64).reshape(-1, width)[first])
    status, _, message = _rotkit.element_message(representation, element, normalize)
    exc = EXCEPTION_OF_STATUS[status]
    more = f" ({invalid} of the elements are refused)" if invalid > 1 else ""
    raise exc(f"{what}[{first}]: {message}{more}")


def check(result, values, representation, what, normalize=False):
    """The output of a batch call, after raising for the first refused element (if any)."""
    if result[3]:
        raise_first_invalid(result, values, representation, what, normalize)
    return result[0]
