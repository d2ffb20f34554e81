"""rotkit.Slerp and rotkit.RotationSpline: scipy 1.10's interpolators of rotations at key times,
on rotkit's batch engine (Slerp) and RotationSpline (spline.hpp).

Conventions: docs/CONVENTIONS.md §5a; the shapes of the key times and rotations are checked as
scipy checks them, the key times' values by the library's check_key_times (spline.hpp), and
refused quaternions with the C++ library's messages.
"""
import math

import numpy as np

from . import _core, _rotkit
from ._arguments import _NEGATE_W, _ORDER, _require_unit
from ._core import check, threads
from ._rotation import Rotation


def _key_times(times, rotations, who, ndim_message):
    """The key times of Slerp and RotationSpline as a float64 array, their shape checked as scipy
    checks it (with each class's own scipy wording), their values by the library's
    check_key_times (finite, strictly increasing: InvalidInput, a ValueError as scipy's, or
    NonFiniteInput, naming the first bad time)."""
    if not isinstance(rotations, Rotation):
        raise TypeError("`rotations` must be a `Rotation` instance.")
    if rotations.single:
        raise ValueError("`rotations` must be a sequence of rotations.")
    if len(rotations) < 2:  # (scipy 1.10 has no empty Rotation: its from_quat refuses one)
        raise ValueError("`rotations` must contain at least 2 rotations.")
    _require_unit(rotations._quat, "`rotations`")  # the key made with normalize=False, named
    times = np.array(times, dtype=np.float64)  # a copy: the caller's array may change later
    if times.ndim != 1:
        raise ValueError(ndim_message.format(times.ndim))
    if times.shape[0] != len(rotations):
        raise ValueError("Expected number of rotations to be equal to number of timestamps given, got "
                         f"{len(rotations)} rotations and {times.shape[0]} timestamps.")
    _rotkit.check_key_times(times, who)  # the library's rule and messages (spline.hpp)
    return times


class Slerp:
    """Spherical linear interpolation of rotations at increasing key times (scipy's Slerp):
    between keys i and i+1, the rotation along the shorter arc at the fraction of the time."""

    def __init__(self, times, rotations):
        self._times = _key_times(times, rotations, "Slerp",
                                 "Expected times to be specified in a 1 dimensional array, got {} dimensions.")
        self.rotations = rotations
        self._set_times(times)
        self._prepare()

    def _set_times(self, times):
        # scipy 1.10 keeps the key times in the dtype given (int times stay int, and so does
        # timedelta); a copy here, so that changing the caller's array changes nothing.
        given = np.asarray(times)
        keep = np.issubdtype(given.dtype, np.integer) or np.issubdtype(given.dtype, np.floating)
        self.times = given.copy() if keep else self._times.copy()
        self.timedelta = np.diff(self.times)

    def _prepare(self):
        # The rotation vector from each key to the next, log(q_i⁻¹ q_{i+1}), |r| <= π (the
        # shorter arc), once; each call is then exp(α r) composed onto q_i, as scipy computes it.
        # scipy 1.10 exposes them as the attribute `rotvecs` (N − 1, 3). The interpolation reads
        # private copies of them and of the keys, so assigning to `rotvecs`, or to the Rotation
        # given as keys, later changes no result.
        q = self._quat = self.rotations._quat.copy()
        q0_inv = q[:-1] * _NEGATE_W
        d = check(_rotkit.multiply(q0_inv, np.ascontiguousarray(q[1:]), _ORDER, False, threads(), False), q,
                  "quat-xyzw", "quat")
        self._rotvecs = check(_rotkit.quat_to_rotvec(d, _ORDER, False, threads(), False), d, "quat-xyzw", "quat")
        self.rotvecs = self._rotvecs.copy()

    def __getstate__(self):
        return self.times, self.rotations

    def __setstate__(self, state):
        times, self.rotations = state
        self._times = np.asarray(times, dtype=np.float64)
        self._set_times(times)
        self._prepare()

    def __call__(self, times):
        """The interpolated rotations at `times` (a float: a single rotation; (N,): N)."""
        given = np.asarray(times)
        if given.dtype == object and any(x is None for x in given.reshape(-1)):
            # np.asarray(None, float) is NaN; scipy 1.10 raises TypeError (it compares the times)
            raise TypeError("Slerp: an interpolation time is None; times must be numbers")
        compute_times = np.asarray(given, dtype=np.float64)
        if compute_times.ndim > 1:
            raise ValueError("`times` must be at most 1-dimensional.")
        single = compute_times.ndim == 0
        t = compute_times.reshape(-1)
        if single:  # one time: Python's float tests cost a tenth of numpy's reductions
            x = float(compute_times)
            finite, inside = math.isfinite(x), self._times[0] <= x <= self._times[-1]
        else:
            finite = bool(np.all(np.isfinite(t)))
            inside = not t.size or (t.min() >= self._times[0] and t.max() <= self._times[-1])
        if not finite:
            raise _core.NonFiniteInput("Slerp: an interpolation time is NaN or Inf; finite times are required")
        if not inside:
            raise ValueError("Interpolation times must be within the range "
                             f"[{self._times[0]}, {self._times[-1]}], both inclusive.")
        # The interval of each time: a key time ends the interval before it (alpha = 1), as in
        # scipy, so the sign of the quaternion returned at a key is scipy's too.
        res = _rotkit.slerp_keys(self._times, self._quat, self._rotvecs, t, threads())
        out = check(res, self.rotations._quat, "quat-xyzw", "quat")
        return Rotation._from_rows(out, single)


class RotationSpline:
    """A C2 spline of rotations through keys at increasing times, with continuous angular
    velocity and acceleration (scipy's RotationSpline; RotationSpline in spline.hpp, whose key
    rates are solved to rounding, where scipy 1.10 stops at 1e-9).

    Attributes as scipy 1.10's: times, rotations, interpolator (the segment cubics of the
    rotation vectors as a scipy.interpolate.PPoly, coefficients (4, N − 1, 3)), and the class
    attributes MAX_ITER and TOL of scipy's stopping rule (rotkit's solve does not use them:
    it iterates to rounding, at most 100 times, and raises if it does not get there)."""

    # scipy 1.10's iteration cap and tolerance, kept for code that reads them.
    MAX_ITER = 10
    TOL = 1e-9

    def __init__(self, times, rotations):
        times = _key_times(times, rotations, "RotationSpline", "`times` must be 1-dimensional, got {} dimensions.")
        self.times = times
        self.rotations = rotations
        self._spline = _rotkit.Spline(np.ascontiguousarray(times), rotations._quat)
        self._interpolator = None

    @property
    def interpolator(self):
        """The rotation vectors of the segments as a piecewise cubic in t (scipy 1.10's
        attribute): on [t_k, t_{k+1}], θ_k(t) = c[0] τ³ + c[1] τ² + c[2] τ (τ = t − t_k, c[3] = 0;
        coefficients (4, N − 1, 3), rad), the rotation being rotations[k] * Rotation.from_rotvec(θ_k).
        These are rotkit's own cubics (RotationSpline::power_coefficients, spline.hpp), made on
        first use; a scipy.interpolate.PPoly, which needs scipy (ImportError without it)."""
        if self._interpolator is None:
            from scipy.interpolate import PPoly  # scipy's type, as scipy's attribute is
            self._interpolator = PPoly(self._spline.power_coefficients(), self.times)
        return self._interpolator

    def __getstate__(self):
        return self.times, self.rotations

    def __setstate__(self, state):
        self.__init__(*state)

    def __call__(self, times, order=0):
        """order 0: the rotations at `times`; 1: the angular rates (rad/s), 2: the angular
        accelerations (rad/s²), (3,) for a scalar time, else (N, 3). Outside the key times the
        end segments are extrapolated, as in scipy."""
        if order not in (0, 1, 2):
            raise ValueError("`order` must be 0, 1 or 2.")
        order = int(order)  # scipy takes any value equal to 0, 1 or 2 (1.0, True, numpy ints)
        t = np.asarray(times, dtype=np.float64)
        if t.ndim > 1:
            raise ValueError("`times` must be at most 1-dimensional.")
        single = t.ndim == 0
        out = self._spline.evaluate(np.ascontiguousarray(t.reshape(-1)), order)
        if order == 0:
            return Rotation._from_rows(out, single)
        return out[0] if single else out
