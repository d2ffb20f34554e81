"""rotkit.Rotation and rotkit.Slerp: scipy 1.10's scipy.spatial.transform API on rotkit's
batch engine.

Conventions: docs/CONVENTIONS.md §5a. Where scipy's semantics differ from rotkit's native API,
this module follows scipy: quaternions are scalar-last (x, y, z, w), from_quat normalizes, and
at gimbal lock as_euler sets the *third* angle to zero and warns with UserWarning. Bad input
raises rotkit's exceptions, which derive from ValueError (scipy's type for the same input),
with the C++ library's messages. The places where rotkit chooses not to copy scipy are listed
in docs/python.md.

A Rotation holds an (N, 4) C-contiguous float64 array of unit quaternions, scalar last, and
a flag for a single rotation; every method hands that array to the batch engine as it is.
"""
import math
import numbers
import operator
import warnings

import numpy as np

from . import _core, _rotkit
from ._core import check, threads

_ORDER = "xyzw"
# (x, y, z, w) -> (x, y, z, −w): the inverse rotation as scipy writes it; one broadcast
# product (an in-place `q[:, 3] *= -1` on the strided column costs ~10x more for one element).
_NEGATE_W = np.array([1.0, 1.0, 1.0, -1.0])
# RotationMatrix::from_drifted's default (drift_tolerance<double>(), tolerances.hpp): the largest
# max|MᵀM − I| from_matrix takes for rounding drift and projects onto the nearest rotation.
DRIFT_TOLERANCE = _rotkit.RotationBase._drift_tolerance()
_LOCK_WARNING = ("Gimbal lock detected. Setting third angle to zero since it is not possible to uniquely "
                 "determine all angles.")


def _quat_format(scalar_first):
    """The conversion engine's name of the quaternion order given to from_quat."""
    return "quat-wxyz" if scalar_first else "quat-xyzw"


def _rows(x, width):
    """x as an (n, width) view without copying when it is C-contiguous float64 already."""
    return np.ascontiguousarray(x, dtype=np.float64).reshape(-1, width)


def _parse_euler_sequence(seq, allow_short):
    """(sequence for the batch engine, number of given axes). A 1- or 2-axis sequence (scipy's
    from_euler accepts them) is padded to a valid 3-axis one whose extra angles are zero; a
    malformed one raises InvalidEulerSequence with the library's message (about `seq`)."""
    if not isinstance(seq, str):
        raise TypeError(f"seq must be a str such as 'ZYX' or 'xyz', got {type(seq).__name__}")
    num = len(seq)
    if allow_short and num in (1, 2):
        last = seq[-1].lower()
        pad = next(c for c in "xyz" if c != last)
        if seq[-1].isupper():
            pad = pad.upper()
        full = seq + pad + (seq if num == 1 else "")
        try:
            _rotkit.check_sequence(full)
        except _core.InvalidEulerSequence as e:
            # The padding comes after the given letters: the positions in the message hold.
            raise _core.InvalidEulerSequence(str(e).replace(f'"{full}"', f'"{seq}"')) from None
        return full, num
    if allow_short and num != 3:
        raise _core.InvalidEulerSequence(
            f'rotkit::EulerSequence: "{seq}" is not an Euler sequence: from_euler takes 1 to 3 axis letters, '
            'upper case for intrinsic rotations (about the moving axes, e.g. "ZYX") or lower case for extrinsic '
            'ones (about the fixed axes, e.g. "xyz"), with consecutive letters different')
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
        if status != 0:
            exc = _core._EXCEPTION_OF_STATUS.get(status, _core.InvalidInput)
            raise exc(f"quat[{i}] of {label}: {message}{more}")
    _core.raise_first_invalid(res, operands[0][1], "quat-xyzw", "quat")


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
        if not np.all(np.isfinite(rows[bad])):
            raise _core.NonFiniteInput(f"{what}[{bad}]: an entry is NaN or Inf; finite values are required")
        raise _core.NotARotation(f"{what}[{bad}]: {message}")
    return fixed


def _matrix_rows_to_quat(rows):
    """The quaternions (n, 4) xyzw of the row-major matrices rows ((n, 9)) as scipy's from_matrix
    takes them: rotations within 128 eps as they are, matrices whose defect is drift (up to
    DRIFT_TOLERANCE) projected onto their nearest rotation, anything else refused with the
    library's message for the first such matrix."""
    res = _rotkit.matrix_to_quat(rows, _ORDER, threads(), True)
    if not res[3]:
        return res[0]
    status = res[1]
    refused = np.flatnonzero(status != 0)
    not_orthonormal = refused[status[refused] == 5]  # not_a_rotation: maybe drift
    other = refused[status[refused] != 5]  # NaN/Inf, reflections: the strict message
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


class Rotation(_rotkit.RotationBase):
    """Rotation in 3 dimensions (scipy.spatial.transform.Rotation's API, scipy 1.10).

    Create it with the from_... methods (from_quat, from_matrix, from_rotvec, from_euler,
    from_mrp), identity, random, align_vectors or concatenate; not with the constructor,
    which, as scipy's, takes quaternions (x, y, z, w) and is kept for compatibility.

    The storage (_quat, _single) and the methods most often called on one rotation (from_quat,
    as_quat, from_matrix, as_matrix, from_rotvec, as_rotvec, from_euler, as_euler, apply, *,
    inv, magnitude, from_mrp, as_mrp) are in the C base RotationBase (python/src/rotation_base.cpp):
    for a single rotation they run there without a Python frame, on the same batch functions;
    anything else goes to the general path here, the method of the same name with a leading
    underscore.
    """

    __slots__ = ()

    def __init__(self, quat, normalize=True, copy=True, *, scalar_first=False):
        quat = np.asarray(quat, dtype=np.float64)
        if quat.ndim not in (1, 2) or quat.shape[-1] != 4:
            raise ValueError(f"Expected `quat` to have shape (4,) or (N x 4), got {quat.shape}.")
        self._single = quat.ndim == 1
        given = rows = quat.reshape(-1, 4)
        if scalar_first:
            rows = np.roll(rows, -1, axis=1)  # (w, x, y, z) -> (x, y, z, w), a new array
        if normalize:
            res = _rotkit.normalize_quat(rows, threads(), False)
            if res[3]:
                _core.raise_first_invalid(res, given, _quat_format(scalar_first), "quat", normalize=True)
            self._quat = res[0]
        else:
            self._quat = rows if scalar_first else (
                np.array(rows, order="C", copy=True) if copy else np.ascontiguousarray(rows))

    @classmethod
    def _from_rows(cls, q, single):
        """Wraps an (N, 4) C-contiguous float64 array of unit quaternions (no check, no copy)."""
        r = cls.__new__(cls)
        r._quat = q
        r._single = bool(single)
        return r

    # ---- the single / stack distinction ----------------------------------------------------
    @property
    def single(self):
        """Whether this instance represents a single rotation."""
        return self._single

    def __len__(self):
        if self._single:
            raise TypeError("Single rotation has no len().")
        return self._quat.shape[0]

    def __bool__(self):
        return True

    def __getitem__(self, indexer):
        if self._single:
            raise TypeError("Single rotation is not subscriptable.")
        q = self._quat[indexer]
        if q.ndim not in (1, 2):
            # None, a bool or a 2-D index array add a dimension: scipy refuses them in its
            # constructor, with this message.
            raise ValueError(f"Expected `quat` to have shape (4,) or (N x 4), got {q.shape}.")
        # Every Rotation owns its quaternions (as scipy's): a slice or an integer index is a view
        # of this one's storage, so it is copied; fancy and boolean indexing copy already.
        rows = q.reshape(-1, 4)
        if np.may_share_memory(rows, self._quat):
            rows = rows.copy()
        return self._from_rows(np.ascontiguousarray(rows), q.ndim == 1)

    def __setitem__(self, indexer, value):
        if self._single:
            raise TypeError("Single rotation is not subscriptable.")
        if not isinstance(value, Rotation):
            raise TypeError("value must be a Rotation object")
        self._quat[indexer] = value.as_quat()

    def __iter__(self):
        if self._single:
            raise TypeError("Single rotation is not subscriptable.")
        for i in range(self._quat.shape[0]):
            yield self._from_rows(self._quat[i:i + 1].copy(), True)  # its own copy, as r[i]

    def __repr__(self):
        q = self.as_quat()
        return f"rotkit.Rotation.from_quat({np.array2string(q, separator=', ', precision=17)})"

    # ---- pickling and copying (workers of Dask receive Rotations this way) -----------------
    def __getstate__(self):
        return self._quat, self._single

    def __setstate__(self, state):
        q, single = state
        self._quat = np.ascontiguousarray(q, dtype=np.float64).reshape(-1, 4)
        self._single = bool(single)

    def __copy__(self):
        return self._from_rows(self._quat.copy(), self._single)

    def __deepcopy__(self, memo):
        return self.__copy__()

    # ---- quaternions -----------------------------------------------------------------------
    @classmethod
    def _from_quat(cls, quat, *, scalar_first=False):
        """General path of from_quat (rotation_base.cpp has its fast path and documentation)."""
        given = q = np.asarray(quat, dtype=np.float64)
        if q.ndim not in (1, 2) or q.shape[-1] != 4:
            raise ValueError(f"Expected `quat` to have shape (4,) or (N x 4), got {q.shape}.")
        if scalar_first:
            q = np.roll(q, -1, axis=-1)  # (w, x, y, z) -> (x, y, z, w)
        res = _rotkit.normalize_quat(q, threads(), False)  # (any shape of 4k values: no reshape)
        if res[3]:
            _core.raise_first_invalid(res, given, _quat_format(scalar_first), "quat", normalize=True)
        return cls._from_rows(res[0], q.ndim == 1)

    def _as_quat(self, canonical=False, *, scalar_first=False):
        """General path of as_quat (rotation_base.cpp has its fast path and documentation)."""
        q = self._quat.copy()
        if canonical:
            # CONVENTIONS §4 (and scipy >= 1.11): w > 0, or where w = 0 the first non-zero of
            # (x, y, z) positive.
            x, y, z, w = q.T
            first = np.where(x != 0, x, np.where(y != 0, y, z))
            q[(w < 0) | ((w == 0) & (first < 0))] *= -1
        if scalar_first:
            q = np.roll(q, 1, axis=1)  # (x, y, z, w) -> (w, x, y, z)
        return q[0] if self._single else q

    # ---- matrices --------------------------------------------------------------------------
    @classmethod
    def _from_matrix(cls, matrix):
        """General path of from_matrix (rotation_base.cpp has its fast path and documentation):
        a matrix whose only defect is drift (max|MᵀM − I| <= DRIFT_TOLERANCE, det > 0) is taken
        as its nearest rotation (RotationMatrix::from_drifted); others are refused."""
        m = np.asarray(matrix, dtype=np.float64)
        if m.ndim not in (2, 3) or m.shape[-2:] != (3, 3):
            raise ValueError(f"Expected `matrix` to have shape (3, 3) or (N, 3, 3), got {m.shape}")
        return cls._from_rows(_matrix_rows_to_quat(_rows(m, 9)), m.ndim == 2)

    def _as_matrix(self):
        """General path of as_matrix (rotation_base.cpp has its fast path and documentation)."""
        res = _rotkit.quat_to_matrix(self._quat, _ORDER, False, threads(), False)
        if res[3]:  # (the stored quaternions are valid unless made with normalize=False)
            _core.raise_first_invalid(res, self._quat, "quat-xyzw", "quat")
        return res[0].reshape(3, 3) if self._single else res[0].reshape(-1, 3, 3)

    # ---- rotation vectors ------------------------------------------------------------------
    @classmethod
    def _from_rotvec(cls, rotvec, degrees=False):
        """General path of from_rotvec (rotation_base.cpp has its fast path and documentation)."""
        v = np.asarray(rotvec, dtype=np.float64)
        if v.ndim not in (1, 2) or v.shape[-1] != 3:
            raise ValueError(f"Expected `rot_vec` to have shape (3,) or (N, 3), got {v.shape}")
        if degrees:
            v = np.deg2rad(v)
        rows = _rows(v, 3)
        res = _rotkit.rotvec_to_quat(rows, _ORDER, threads(), False)
        return cls._from_rows(check(res, rows, "rotvec", "rotvec"), v.ndim == 1)

    def _as_rotvec(self, degrees=False):
        """General path of as_rotvec (rotation_base.cpp has its fast path and documentation)."""
        res = _rotkit.quat_to_rotvec(self._quat, _ORDER, False, threads(), False)
        if res[3]:
            _core.raise_first_invalid(res, self._quat, "quat-xyzw", "quat")
        v = res[0]
        if degrees:
            v = np.rad2deg(v)
        return v[0] if self._single else v

    # ---- Euler angles ----------------------------------------------------------------------
    @classmethod
    def _from_euler(cls, seq, angles, degrees=False):
        """General path of from_euler (rotation_base.cpp has its fast path and documentation)."""
        full, num = _parse_euler_sequence(seq, allow_short=True)
        a, single = _angles_rows(angles, num)
        if degrees:
            a = np.deg2rad(a)
        rows = _rows(a, 3)
        res = _rotkit.euler_to_quat(full, rows, _ORDER, threads(), False)
        return cls._from_rows(check(res, rows, "euler-" + full, "angles"), single)

    def _as_euler(self, seq, degrees=False):
        """General path of as_euler (rotation_base.cpp has its fast path and documentation);
        every gimbal lock comes here, so the warning is issued in one place."""
        if not isinstance(seq, str):  # scipy: TypeError (len() or re of a non-str)
            raise TypeError(f"seq must be a str of 3 axis letters such as 'ZYX' or 'xyz', got {type(seq).__name__}")
        if len(seq) != 3:
            raise _core.InvalidEulerSequence(f"Expected 3 axes, got {seq}.")
        _parse_euler_sequence(seq, allow_short=False)
        return self._angles_of(_rotkit.quat_to_euler(self._quat, _ORDER, seq, "zero_third", False, threads(), False,
                                                     False), degrees)

    def _angles_of(self, res, degrees):
        """Euler or Davenport angles from the engine's result (policy zero_third): raises for a
        refused quaternion, warns at gimbal lock (attributed to the caller of as_euler /
        as_davenport: as_euler's C method has no frame), then degrees and the single shape."""
        a = check(res, self._quat, "quat-xyzw", "quat")
        if res[4]:
            warnings.warn(_LOCK_WARNING, UserWarning, stacklevel=3)
        if degrees:
            a = np.rad2deg(a)
        return a[0] if self._single else a

    # ---- Davenport angles (davenport.hpp; scipy >= 1.11) -------------------------------------
    @classmethod
    def from_davenport(cls, axes, order, angles, degrees=False):
        """From Davenport angles (scipy >= 1.11): rotations about 1 to 3 unit axes (rows of
        `axes`, (3,) or (n, 3)), the second perpendicular to the first and third (within 128
        eps; CONVENTIONS §5), `order` 'e'/'extrinsic' (fixed axes) or 'i'/'intrinsic' (moving
        axes); angles in radians (degrees if `degrees`) shaped as from_euler takes them. Unlike
        scipy, axes that are not unit within 128 eps are refused (normalize them first)."""
        intrinsic = _davenport_order(order)
        ax = np.asarray(axes, dtype=np.float64)
        if ax.ndim == 1:
            ax = ax[None, :]
        if ax.ndim != 2 or ax.shape[-1] != 3 or not 1 <= ax.shape[0] <= 3:
            raise ValueError(f"Expected axes of shape (3,) or (n, 3) with 1 <= n <= 3, got {np.shape(axes)}.")
        num = ax.shape[0]
        a, single = _angles_rows(angles, num)
        if degrees:
            a = np.deg2rad(a)
        if num < 3:
            # The missing rotations have angle 0 about axes that keep the sequence valid: after
            # (n1) or (n1, n2) come (n2', n1) with n2' perpendicular to n1 (an angle of 0 about
            # any axis is the identity).
            if num == 1:
                n1 = ax[0]
                helper = np.eye(3)[int(np.argmin(np.abs(n1)))]
                n2 = np.cross(n1, helper)
                ax = np.stack([n1, n2 / np.linalg.norm(n2), n1])
            else:
                ax = np.stack([ax[0], ax[1], ax[0]])
        rows = _rows(a, 3)
        res = _rotkit.davenport_to_quat(np.ascontiguousarray(ax), intrinsic, rows, _ORDER, False)
        if res[3]:
            raise _core.NonFiniteInput(f"angles[{res[5]}]: an angle is NaN or Inf; finite angles are required")
        return cls._from_rows(res[0], single)

    def as_davenport(self, axes, order, degrees=False):
        """Davenport angles (scipy >= 1.11) about the three axes (rows of `axes`, (3, 3)), radians
        (degrees if `degrees`): (3,) or (N, 3), in davenport.hpp's canonical ranges (Euler's for
        coordinate axes). At gimbal lock the third angle is set to 0 with a UserWarning (scipy's
        policy; rotkit.native.quat_to_davenport offers the others and the flags)."""
        intrinsic = _davenport_order(order)
        ax = np.asarray(axes, dtype=np.float64)
        if ax.shape != (3, 3):
            raise ValueError(f"Expected `axes` to be of shape (3, 3), got {ax.shape}.")
        return self._angles_of(_rotkit.quat_to_davenport(self._quat, _ORDER, np.ascontiguousarray(ax), intrinsic,
                                                         "zero_third", False, False, False), degrees)

    # ---- modified Rodrigues parameters (rodrigues.hpp) ---------------------------------------
    @classmethod
    def _from_mrp(cls, mrp):
        """General path of from_mrp (rotation_base.cpp has its fast path and documentation)."""
        p = np.asarray(mrp, dtype=np.float64)
        if p.ndim not in (1, 2) or p.shape[-1] != 3:
            raise ValueError(f"Expected `mrp` to have shape (3,) or (N, 3), got {p.shape}")
        rows = _rows(p, 3)
        res = _rotkit.mrp_to_quat(rows, _ORDER, threads(), False)
        if res[3]:
            first = res[5]
            raise _core.NonFiniteInput(f"mrp[{first}]: a component is NaN or Inf; finite values are required")
        return cls._from_rows(res[0], p.ndim == 1)

    def _as_mrp(self):
        """General path of as_mrp (rotation_base.cpp has its fast path and documentation)."""
        res = _rotkit.quat_to_mrp(self._quat, _ORDER, False, threads(), False)
        if res[3]:
            _core.raise_first_invalid(res, self._quat, "quat-xyzw", "quat")
        return res[0][0] if self._single else res[0]

    # ---- construction of special rotations -------------------------------------------------
    @classmethod
    def identity(cls, num=None):
        """The identity rotation (single if num is None, else num of them)."""
        if num is None:
            q = np.zeros((1, 4))
        else:
            q = np.zeros((num, 4))
        q[:, 3] = 1
        return cls._from_rows(q, num is None)

    @classmethod
    def random(cls, num=None, random_state=None):
        """Uniformly distributed rotations (Haar measure; UniformRotationSampler, random.hpp):
        single if num is None. `random_state`: an int in [0, 2**32) is the sampler's seed; None
        (numpy's global state), a numpy Generator or RandomState draws the sampler's 64-bit seed.
        So the same state gives the same rotations; they are not the numbers scipy draws for that
        state (docs/python.md)."""
        rs = np.random.mtrand._rand if random_state is None else random_state
        if isinstance(rs, (int, np.integer)):
            # An int is the sampler's seed itself (a RandomState made from it would cost more
            # than drawing a small batch), in numpy's range for seeds, with its message.
            if not 0 <= int(rs) < 2 ** 32:
                raise ValueError("Seed must be between 0 and 2**32 - 1")
            seed = int(rs)
        elif isinstance(rs, np.random.Generator):
            seed = int(rs.integers(0, 2 ** 63, dtype=np.int64))
        elif isinstance(rs, np.random.RandomState):
            seed = int(rs.randint(0, 2 ** 63 - 1, dtype=np.int64))
        else:
            raise ValueError(f"{random_state!r} cannot be used to seed a numpy.random.RandomState instance")
        n = 1 if num is None else _count(num, "num")
        return cls._from_rows(_rotkit.random_quats(n, seed, threads()), num is None)

    @classmethod
    def align_vectors(cls, a, b, weights=None, return_sensitivity=False):
        """The rotation R (single) that best maps the vectors b onto a: a_i ≈ R b_i, minimizing
        ½ Σ w_i ‖a_i − R b_i‖² (Wahba's problem; align_vectors in alignment.hpp). Returns
        (rotation, rssd) or, with return_sensitivity, (rotation, rssd, sensitivity (3, 3)).
        Observations that do not fix the rotation (fewer than two non-collinear pairs with
        positive weight) raise InvalidInput, where scipy 1.10 warns and returns one of the
        many solutions."""
        a = np.asarray(a, dtype=np.float64)
        b = np.asarray(b, dtype=np.float64)
        if a.ndim != 2 or a.shape[-1] != 3:
            raise ValueError(f"Expected input `a` to have shape (N, 3), got {a.shape}")
        if b.ndim != 2 or b.shape[-1] != 3:
            raise ValueError(f"Expected input `b` to have shape (N, 3), got {b.shape}")
        if a.shape != b.shape:
            raise ValueError("Expected inputs `a` and `b` to have same shapes, got "
                             f"{a.shape} and {b.shape} respectively.")
        if weights is None:
            w = np.ones(a.shape[0])
        else:
            w = np.asarray(weights, dtype=np.float64)
            if w.ndim != 1:
                raise ValueError(f"Expected `weights` to be 1 dimensional, got shape {w.shape}.")
            if w.shape[0] != a.shape[0]:
                raise ValueError("Expected `weights` to have number of values equal to number of input vectors, "
                                 f"got {w.shape[0]} values and {a.shape[0]} vectors.")
            if np.any(w < 0):
                raise ValueError("`weights` may not contain negative values")
        q, rssd, sensitivity = _rotkit.align_vectors(_rows(a, 3), _rows(b, 3), np.ascontiguousarray(w))
        rot = cls._from_rows(q, True)
        if return_sensitivity:
            return rot, np.float64(rssd), sensitivity
        return rot, np.float64(rssd)

    @classmethod
    def concatenate(cls, rotations):
        """One stack of the rotations of a sequence of Rotation objects (single or stacks)."""
        if not all(isinstance(x, Rotation) for x in rotations):
            raise TypeError("input must contain Rotation objects only")
        qs = [x._quat for x in rotations]
        return cls._from_rows(np.ascontiguousarray(np.concatenate(qs, axis=0)), False)

    @classmethod
    def create_group(cls, group, axis="Z"):
        """A 3-D point group: 'I' (icosahedral, 60), 'O' (octahedral, 24), 'T' (tetrahedral,
        12), 'Dn' (dihedral, 2n) or 'Cn' (cyclic, n), with the n-fold axis of Cn and Dn along
        `axis` (x, y or z, either case). The same set of rotations as scipy's; the order of
        the elements is rotkit's own (docs/python.md)."""
        from ._groups import create_group
        return cls._from_rows(create_group(group, axis), False)

    # ---- operations ------------------------------------------------------------------------
    def _mul(self, other):
        """The general path of * (R = R_self R_other: apply other first; either side may be a
        single rotation or a stack of one, else the lengths must be equal). The fast path for
        two single rotations is RotationBase's nb_multiply (rotation_base.cpp)."""
        if not isinstance(other, Rotation):
            return NotImplemented
        a, b = self._quat, other._quat
        na, nb = a.shape[0], b.shape[0]
        if na != nb:
            if na == 1:
                a = np.ascontiguousarray(np.broadcast_to(a, b.shape))
            elif nb == 1:
                b = np.ascontiguousarray(np.broadcast_to(b, a.shape))
            else:
                raise ValueError("Expected equal number of rotations in both or a single rotation in either "
                                 f"object, got {na} rotations in first and {nb} rotations in second object.")
        res = _rotkit.multiply(a, b, _ORDER, False, threads(), False)
        if res[3]:  # a quaternion made with normalize=False that is not unit: say whose
            _raise_refused_operand(res, [("the left operand of *", self._quat),
                                         ("the right operand of *", other._quat)])
        return self._from_rows(res[0], self._single and other._single)

    def _inv(self):
        """General path of inv (rotation_base.cpp has its fast path and documentation)."""
        return self._from_rows(self._quat * _NEGATE_W, self._single)

    def __pow__(self, n, modulus=None):
        """self composed with itself n times (scipy >= 1.11): for any real n, the rotation about
        the same axis by n times the angle of the rotation vector (|angle| <= π, the principal
        root for fractional n), Rotation.from_rotvec(n * self.as_rotvec()); n = 0 gives the
        identity, 1 a copy and -1 the inverse exactly."""
        if modulus is not None:
            raise NotImplementedError("modulus not supported")
        if not isinstance(n, numbers.Real) and not (isinstance(n, np.ndarray) and n.ndim == 0 and
                                                    np.issubdtype(n.dtype, np.number)):
            return NotImplemented  # Python's TypeError, as for a scipy Rotation and a str
        n = float(n)
        if not math.isfinite(n):
            raise _core.NonFiniteInput(f"the power n is {n}; a finite power is required")
        if n == 0:
            return type(self).identity(None if self._single else len(self))
        if n == 1:
            return self.__copy__()
        if n == -1:
            return self.inv()
        return type(self).from_rotvec(n * self.as_rotvec())  # (3,) or (N, 3): single or stack kept

    def approx_equal(self, other, atol=None, degrees=False):
        """Whether `other` is within `atol` of this rotation (scipy >= 1.11): the angle of
        other * self⁻¹ (magnitude) below atol, radians (degrees if `degrees`), 1e-8 rad if not
        given. A bool for single rotations, else (N,) bools; the lengths broadcast as in *."""
        if atol is None:
            if degrees:
                warnings.warn("atol must be set to use the degrees flag, defaulting to 1e-8 radians.", stacklevel=2)
            atol = 1e-8
        elif degrees:
            atol = np.deg2rad(atol)
        return (other * self.inv()).magnitude() < atol

    def _apply(self, vectors, inverse=False):
        """General path of apply (rotation_base.cpp has its fast path and documentation)."""
        v = np.asarray(vectors, dtype=np.float64)
        if v.ndim not in (1, 2) or v.shape[-1] != 3:
            raise ValueError(f"Expected input of shape (3,) or (P, 3), got {v.shape}.")
        single_vector = v.ndim == 1
        v = _rows(v, 3)
        q = self._quat * _NEGATE_W if inverse else self._quat
        n, p = q.shape[0], v.shape[0]
        if n == 1 and p != 1:
            # One rotation for many vectors: one matrix, then a matrix product (BLAS).
            R = check(_rotkit.quat_to_matrix(q, _ORDER, False, threads(), False), q, "quat-xyzw", "quat")
            out = v @ R.reshape(3, 3).T
        else:
            if p == 1 and n != 1:
                v = np.ascontiguousarray(np.broadcast_to(v, (n, 3)))
            elif n != p:
                raise ValueError("Expected equal numbers of rotations and vectors , or a single rotation, or a "
                                 f"single vector, got {n} rotations and {p} vectors.")
            res = _rotkit.rotate(q, _ORDER, v, False, threads(), False)
            if res[3]:
                bad = res[5]
                if not np.all(np.isfinite(v[bad])):
                    raise _core.NonFiniteInput(f"vectors[{bad}]: a vector entry is NaN or Inf; finite values are "
                                               "required")
            out = check(res, q, "quat-xyzw", "quat")
        if self._single and single_vector:
            return out[0]
        return out

    def _magnitude(self):
        """General path of magnitude (rotation_base.cpp has its fast path and documentation)."""
        res = _rotkit.magnitude(self._quat, _ORDER, False, threads(), False)
        if res[3]:
            _core.raise_first_invalid(res, self._quat, "quat-xyzw", "quat")
        return res[0].item(0) if self._single else res[0].reshape(-1)

    def mean(self, weights=None):
        """The weighted chordal L2 mean (a single rotation): the top eigenvector of
        Σ w_i q_i q_iᵀ (chordal_mean, mean.hpp; scipy's definition). weights: (N,), >= 0, not
        all zero. rotkit.native.mean also reports whether the mean is unique."""
        if self._single:
            raise TypeError("Single rotation has no len().")
        n = self._quat.shape[0]
        if weights is None:
            w = np.empty(0)  # equal weights (the C++ side then skips the products by 1)
        else:
            w = np.asarray(weights, dtype=np.float64)
            if w.ndim != 1:
                raise ValueError(f"Expected `weights` to be 1 dimensional, got shape {w.shape}.")
            if w.shape[0] != n:
                raise ValueError("Expected `weights` to have number of values equal to number of rotations, "
                                 f"got {w.shape[0]} values and {n} rotations.")
            if np.any(w < 0):
                raise ValueError("`weights` must be non-negative.")
        q, _, _ = _rotkit.chordal_mean(self._quat, np.ascontiguousarray(w))
        return self._from_rows(q, True)

    def reduce(self, left=None, right=None, return_indices=False):
        """q = l * p * r with l from `left` and r from `right` (rotation groups) chosen so that
        q has the smallest magnitude; returns q (and the indices of l and r if asked)."""
        if left is None and right is None:
            reduced = self._from_rows(self._quat.copy(), self._single)
            return (reduced, None, None) if return_indices else reduced
        if right is None:
            right = Rotation.identity()
        elif left is None:
            left = Rotation.identity()
        # The operands' own refusals (normalize=False, not unit), named before their products.
        _require_unit(self._quat, "the rotations reduced")
        _require_unit(left._quat, "`left`")
        _require_unit(right._quat, "`right`")
        # rotkit::reduce_by_groups per rotation (groups.hpp): memory linear in the output.
        q, il, ir = _rotkit.reduce_by_groups(left._quat, self._quat, right._quat)
        reduced = self._from_rows(np.ascontiguousarray(q), self._single)
        if return_indices:
            if self._single:
                il, ir = il[0], ir[0]
            return reduced, il, ir
        return reduced


def _key_times(times, rotations, who, ndim_message, order_message):
    """The key times of Slerp and RotationSpline as a float64 array, checked as scipy checks them
    (with each class's own scipy wording) and finite."""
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
    if not np.all(np.isfinite(times)):
        raise _core.NonFiniteInput(f"{who}: a key time is NaN or Inf; finite times are required")
    if np.any(np.diff(times) <= 0):
        raise ValueError(order_message)
    return times


class Slerp:
    """Spherical linear interpolation of rotations at increasing key times (scipy's Slerp):
    between keys i and i+1, the rotation along the shorter arc at the fraction of the time."""

    def __init__(self, times, rotations):
        self._times = _key_times(times, rotations, "Slerp",
                                 "Expected times to be specified in a 1 dimensional array, got {} dimensions.",
                                 "Times must be in strictly increasing order.")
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
        times = _key_times(times, rotations, "RotationSpline", "`times` must be 1-dimensional, got {} dimensions.",
                           "Values in `times` must be in a strictly increasing order.")
        self.times = times
        self.rotations = rotations
        self._spline = _rotkit.Spline(np.ascontiguousarray(times), rotations._quat)
        self._quat = rotations._quat.copy()  # the keys the spline was built from, for interpolator
        self._interpolator = None

    @property
    def interpolator(self):
        """The rotation vectors of the segments as a piecewise cubic in t (scipy 1.10's
        attribute): on [t_k, t_{k+1}], θ_k(t) = c[0] τ³ + c[1] τ² + c[2] τ (τ = t − t_k, c[3] = 0;
        coefficients (4, N − 1, 3), rad), the rotation being rotations[k] * Rotation.from_rotvec(θ_k).
        These are rotkit's own cubics (RotationSpline::segment_cubic, spline.hpp), made on first
        use; a scipy.interpolate.PPoly, which needs scipy (ImportError without it)."""
        if self._interpolator is None:
            from scipy.interpolate import PPoly  # scipy's type, as scipy's attribute is
            c = _rotkit.RotationBase._spline_coefficients(np.ascontiguousarray(self.times), self._quat)
            self._interpolator = PPoly(c, self.times)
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
