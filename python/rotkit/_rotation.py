"""rotkit.Rotation: scipy 1.10's scipy.spatial.transform.Rotation API on rotkit's batch engine.

Conventions: docs/CONVENTIONS.md §5a. Where scipy's semantics differ from rotkit's native API,
this module follows scipy: quaternions are scalar-last (x, y, z, w), from_quat normalizes, and
at gimbal lock as_euler sets the *third* angle to zero and warns with UserWarning. Bad input
raises rotkit's exceptions, which derive from ValueError (scipy's type for the same input),
with the C++ library's messages. The places where rotkit chooses not to copy scipy are listed
in docs/python.md.

A Rotation holds an (N, 4) C-contiguous float64 array of unit quaternions, scalar last, and
a flag for a single rotation; every method hands that array to the batch engine as it is. The
arguments are prepared and the refusals raised in _arguments.py; Slerp and RotationSpline are
in _interpolation.py (and importable from here, as before).
"""
import math
import numbers
import warnings

import numpy as np

from . import _core, _rotkit
from ._arguments import (DRIFT_TOLERANCE, _LOCK_WARNING, _NEGATE_W, _ORDER, _angles_rows,  # noqa: F401
                         _count, _davenport_order, _drifted_matrices, _matrix_rows_to_quat, _parse_euler_sequence,
                         _quat_format, _raise_davenport_error, _raise_refused_operand, _rows)
from ._core import check, threads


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
        if canonical:
            # The library's sign (batch::canonical_quat; CONVENTIONS §4, scipy >= 1.11); a
            # quaternion made with normalize=False that is not unit is refused, as by every
            # method that computes with it.
            res = _rotkit.canonical_quat(self._quat, _ORDER, threads())
            q = check(res, self._quat, "quat-xyzw", "quat").reshape(-1, 4)
        else:
            q = self._quat.copy()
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
            v = _core.deg2rad(v)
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
            v = _core.rad2deg(v)
        return v[0] if self._single else v

    # ---- Euler angles ----------------------------------------------------------------------
    @classmethod
    def _from_euler(cls, seq, angles, degrees=False):
        """General path of from_euler (rotation_base.cpp has its fast path and documentation)."""
        full, num = _parse_euler_sequence(seq, allow_short=True)
        a, single = _angles_rows(angles, num)
        if degrees:
            a = _core.deg2rad(a)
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
            a = _core.rad2deg(a)
        return a[0] if self._single else a

    # ---- Davenport angles (davenport.hpp; scipy >= 1.11) -------------------------------------
    @classmethod
    def from_davenport(cls, axes, order, angles, degrees=False):
        """From Davenport angles (scipy >= 1.11): rotations about 1 to 3 unit axes (rows of
        `axes`, (3,) or (n, 3)), the second perpendicular to the first and third (within
        rotkit.native.DAVENPORT_ORTHOGONALITY_TOLERANCE; CONVENTIONS §5), `order` 'e'/'extrinsic'
        (fixed axes) or 'i'/'intrinsic' (moving axes); angles in radians (degrees if `degrees`)
        shaped as from_euler takes them. Fewer than 3 axes stand for 3 whose extra angles are 0
        (davenport_padded_axes, davenport.hpp). Unlike scipy, axes that are not unit within
        rotkit.native.UNIT_NORM_TOLERANCE are refused (normalize them first)."""
        intrinsic = _davenport_order(order)
        ax = np.asarray(axes, dtype=np.float64)
        if ax.ndim == 1:
            ax = ax[None, :]
        if ax.ndim != 2 or ax.shape[-1] != 3 or not 1 <= ax.shape[0] <= 3:
            raise ValueError(f"Expected axes of shape (3,) or (n, 3) with 1 <= n <= 3, got {np.shape(axes)}.")
        a, single = _angles_rows(angles, ax.shape[0])
        if degrees:
            a = _core.deg2rad(a)
        rows = _rows(a, 3)
        axes3 = _rotkit.padded_davenport_axes(ax)
        res = _rotkit.davenport_to_quat(axes3, intrinsic, rows, _ORDER, False)
        if res[3]:
            _raise_davenport_error(res, axes3, intrinsic, rows, "angles")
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
        return cls._from_rows(check(res, rows, "mrp", "mrp"), p.ndim == 1)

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
            atol = _core.deg2rad(atol)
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
            if res[3]:  # the first refused element: its vector's message if that is not finite
                given = res[5] if p != 1 else 0  # (one vector broadcast: it is vectors[0])
                _rotkit.require_finite_vector(v[res[5]], given, "vectors")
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
        # rotkit::reduce_by_groups per rotation (groups.hpp): memory linear in the output. It
        # refuses a quaternion that is not unit (normalize=False) naming its operand and index.
        q, il, ir = _rotkit.reduce_by_groups(left._quat, self._quat, right._quat)
        reduced = self._from_rows(np.ascontiguousarray(q), self._single)
        if return_indices:
            if self._single:
                il, ir = il[0], ir[0]
            return reduced, il, ir
        return reduced


# Slerp and RotationSpline import Rotation from here: imported after it is defined.
from ._interpolation import RotationSpline, Slerp  # noqa: E402,F401
