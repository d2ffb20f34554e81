"""rotkit for Python: 3-D rotations on rotkit's C++ batch engine.

    from rotkit import Rotation, Slerp, RotationSpline   # instead of scipy.spatial.transform

rotkit.Rotation, rotkit.Slerp and rotkit.RotationSpline follow scipy 1.10's API (scalar-last quaternions, from_quat
normalizes, gimbal lock zeroes the third angle with a UserWarning); docs/python.md lists the
few places where rotkit deliberately differs. rotkit's own functions (every gimbal-lock
policy with the lock flags and the alternate solution, Euler rates, nearest_rotation, the raw
batch functions with per-element status) are in rotkit.native.

Bad input raises rotkit's exceptions, all ValueError subclasses: InvalidInput, and below it
NotARotation, InvalidQuaternion, InvalidEulerSequence, NonFiniteInput.

rotkit.identify(known, unknown, family, ...) finds which convention (Euler sequence and angle
storage, unit, quaternion order and product, matrix layout, direction) produced a program's
values; its result's convert(unknown) reads them as a Rotation.
"""
from . import native
from ._identify import IdentifyCandidate, IdentifyClass, IdentifyResult, identify
from ._core import (InvalidEulerSequence, InvalidInput, InvalidQuaternion, NonFiniteInput, NotARotation,
                    SingularConfiguration, get_threads, set_threads)
from ._rotation import Rotation, RotationSpline, Slerp

__all__ = ["Rotation", "Slerp", "RotationSpline", "native", "InvalidInput", "NotARotation", "InvalidQuaternion",
           "InvalidEulerSequence", "NonFiniteInput", "SingularConfiguration", "set_threads", "get_threads",
           "identify", "IdentifyResult", "IdentifyCandidate", "IdentifyClass"]
__version__ = "0.1.0"
