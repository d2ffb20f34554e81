"""rotkit's own API beside the scipy-compatible one: every gimbal-lock policy with the lock
flags and the alternate solution, Euler rates for every sequence in both frames,
nearest_rotation, the batch engine's functions on raw arrays with per-element status, the
SO(3) Lie tools (Exp/Log, the Jacobians, ⊕/⊖ with their Jacobians; so3.hpp) on arrays, and the
estimators with their reports (mean, align_vectors with exact_primary, triad,
shortest_rotation; mean.hpp, alignment.hpp).

Arguments are checked as given: arrays must have exactly the shape of one element ((3,), (4,),
(3, 3)) or of a stack of them ((n, 3), (n, 4), (n, 3, 3)), anything else raises InvalidInput
naming the argument and the shapes expected; integers (n, seed, threads) must be integers in
their range (TypeError for a float or a bool, InvalidInput out of range).

Conventions: docs/CONVENTIONS.md (§2 Euler angles and gimbal lock, §3 rates, §4 quaternions,
§5a arrays, §6 bad input). Unlike rotkit.Rotation, quaternions here are in the order you name
(`order="wxyz"`, scalar first, by default, as rotkit's C++ API; or "xyzw"), are not normalized
unless `normalize=True`, and the default gimbal-lock policy is the lecture's ("zero_first").

The raw functions (quat_to_matrix, ..., slerp) never raise for bad elements: they return a
BatchResult whose `out` holds NaN for each refused element, `status` its reason (a code of
STATUS_NAMES; STATUS_CODES gives the code of a name) and `invalid` / `first_invalid` the count
and the first index. Inputs are C-contiguous float64 arrays used in place (anything else is
converted once); the GIL is released during the work (from 64 elements on);
rotkit.set_threads(n) chooses the threads.
"""
from collections import namedtuple

import numpy as np

from . import _core, _rotkit
from ._core import STATUS_CODES, STATUS_NAMES, get_threads, set_threads  # noqa: F401 (re-exported)

BatchResult = namedtuple("BatchResult", "out status gimbal_lock invalid locked first_invalid")
BatchResult.__doc__ = """The result of a raw batch call: out (n, ...) float64 (NaN where refused),
status (n,) uint8 (STATUS_CODES["ok"], else a code of STATUS_NAMES), gimbal_lock (n,) bool or None,
invalid (count of refused elements), locked (count at gimbal lock), first_invalid (-1 if none)."""

EulerSolutions = namedtuple("EulerSolutions", "angles gimbal_lock alternate status")
EulerSolutions.__doc__ = """Euler angles (n, 3) in the canonical ranges, the gimbal-lock flags
(n,) bool, the alternate solution (n, 3) (at gimbal lock: the other policy's solution), and
the per-element status (n,) uint8."""

POLICIES = ("zero_first", "zero_third")

# The library's tolerances (tolerances.hpp, davenport.hpp, mean.hpp, alignment.hpp), as the
# docstrings name them: unit quaternions and axes within UNIT_NORM_TOLERANCE of norm 1, rotation
# matrices within ORTHONORMALITY_TOLERANCE of orthonormal, Davenport axes perpendicular within
# DAVENPORT_ORTHOGONALITY_TOLERANCE; a mean unique beyond MEAN_UNIQUENESS_TOLERANCE; align_vectors'
# largest estimated error ALIGNMENT_DEGENERACY_TOLERANCE (rad).
UNIT_NORM_TOLERANCE = _rotkit.unit_norm_tolerance
ORTHONORMALITY_TOLERANCE = _rotkit.orthonormality_tolerance
DAVENPORT_ORTHOGONALITY_TOLERANCE = _rotkit.davenport_orthogonality_tolerance
MEAN_UNIQUENESS_TOLERANCE = _rotkit.mean_uniqueness_tolerance
ALIGNMENT_DEGENERACY_TOLERANCE = _rotkit.alignment_degeneracy_tolerance


def simd_level():
    """The instruction set the batch engine runs on: "avx512", "avx2", "sse2" or "scalar"
    (capped by the environment variable ROTKIT_SIMD)."""
    return _rotkit.simd_level()


_SHAPES = {3: ("(3,)", "(n, 3)"), 4: ("(4,)", "(n, 4)"), 9: ("(3, 3)", "(n, 3, 3)"), 1: ("()", "(n,)")}
_ELEMENT_SHAPES = {3: (3,), 4: (4,), 9: (3, 3), 1: ()}


def _rows(x, width, name):
    """x as C-contiguous float64 rows (n, width), after checking that its shape is exactly one
    element ((3,), (4,), (3, 3); a scalar for width 1) or a stack of them ((n, 3), (n, 4),
    (n, 3, 3); (n,) for width 1). Anything else raises InvalidInput naming the argument, the
    shapes expected and the shape given: nothing is reinterpreted or truncated."""
    a = np.asarray(x, dtype=np.float64)
    element = _ELEMENT_SHAPES[width]
    if a.shape != element and (a.ndim != len(element) + 1 or a.shape[1:] != element):
        one, stack = _SHAPES[width]
        raise _core.InvalidInput(f"{name}: expected shape {one} or {stack}, got shape {a.shape}")
    return np.ascontiguousarray(a).reshape(-1, width)


def _result(res, shape):
    out, status, lock, invalid, locked, first = res
    return BatchResult(out.reshape(shape), status, None if lock is None else lock.astype(bool), invalid, locked,
                       first)


def _policy(policy):
    if policy not in POLICIES:
        raise _core.InvalidInput(f'policy must be "zero_first" (the lecture\'s) or "zero_third" (scipy\'s), '
                                 f'got {policy!r}')
    return policy


# ---- the batch engine on raw arrays --------------------------------------------------------
def quat_to_matrix(q, order="wxyz", normalize=False):
    """R(q) for (n, 4) quaternions: (n, 3, 3)."""
    q = _rows(q, 4, "q")
    return _result(_rotkit.quat_to_matrix(q, order, normalize, get_threads(), True), (-1, 3, 3))


def matrix_to_quat(R, order="wxyz"):
    """Canonical (w >= 0) quaternions of (n, 3, 3) rotation matrices (Shepperd's method)."""
    R = _rows(R, 9, "R")
    return _result(_rotkit.matrix_to_quat(R, order, get_threads(), True), (-1, 4))


def euler_to_matrix(seq, angles):
    """R of (n, 3) Euler angles (radians, in the order `seq` is written)."""
    a = _rows(angles, 3, "angles")
    return _result(_rotkit.euler_to_matrix(seq, a, get_threads(), True), (-1, 3, 3))


def euler_to_quat(seq, angles, order="wxyz"):
    """q of (n, 3) Euler angles: the product of the three axis quaternions (not sign-normalized)."""
    a = _rows(angles, 3, "angles")
    return _result(_rotkit.euler_to_quat(seq, a, order, get_threads(), True), (-1, 4))


def matrix_to_euler(R, seq, policy="zero_first"):
    """Euler angles (n, 3) of (n, 3, 3) matrices, canonical ranges; at gimbal lock the policy's
    solution, flagged in gimbal_lock."""
    R = _rows(R, 9, "R")
    return _result(_rotkit.matrix_to_euler(R, seq, _policy(policy), get_threads(), True, True), (-1, 3))


def quat_to_euler(q, seq, order="wxyz", policy="zero_first", normalize=False):
    """Euler angles (n, 3) of (n, 4) quaternions (Bernardes & Viollet's direct method),
    canonical ranges; at gimbal lock the policy's solution, flagged in gimbal_lock."""
    q = _rows(q, 4, "q")
    return _result(_rotkit.quat_to_euler(q, order, seq, _policy(policy), normalize, get_threads(), True, True),
                   (-1, 3))


def _axes(axes):
    a = np.asarray(axes, dtype=np.float64)
    if a.shape != (3, 3):
        raise _core.InvalidInput(f"axes: expected shape (3, 3) (one unit axis per row), got shape {a.shape}")
    return np.ascontiguousarray(a)


def davenport_to_quat(axes, angles, intrinsic=True, order="wxyz"):
    """q of Davenport angles (n, 3) (radians) about the three unit axes, rows of `axes` (3, 3),
    the second perpendicular to the others (davenport.hpp, CONVENTIONS §5): intrinsic q_n1(α) ⊗
    q_n2(β) ⊗ q_n3(γ), extrinsic the reverse product."""
    ax = _axes(axes)
    return _result(_rotkit.davenport_to_quat(ax, bool(intrinsic), _rows(angles, 3, "angles"), order, True), (-1, 4))


def quat_to_davenport(q, axes, intrinsic=True, order="wxyz", policy="zero_first", normalize=False):
    """Davenport angles (n, 3) of (n, 4) quaternions about the axes (rows of `axes`, (3, 3)),
    in davenport.hpp's canonical ranges (Euler's for coordinate axes); at gimbal lock the
    policy's solution, flagged in gimbal_lock."""
    ax = _axes(axes)
    return _result(_rotkit.quat_to_davenport(_rows(q, 4, "q"), order, ax, bool(intrinsic), _policy(policy), normalize,
                                             True, True), (-1, 3))


def rotvec_to_quat(r, order="wxyz"):
    """exp: (n, 3) rotation vectors (radians) -> (cos(θ/2), sin(θ/2) n)."""
    r = _rows(r, 3, "r")
    return _result(_rotkit.rotvec_to_quat(r, order, get_threads(), True), (-1, 4))


def quat_to_rotvec(q, order="wxyz", normalize=False):
    """log: (n, 4) quaternions -> rotation vectors of length <= π."""
    q = _rows(q, 4, "q")
    return _result(_rotkit.quat_to_rotvec(q, order, normalize, get_threads(), True), (-1, 3))


def rotvec_to_matrix(r):
    """exp: (n, 3) rotation vectors -> (n, 3, 3) matrices."""
    r = _rows(r, 3, "r")
    return _result(_rotkit.rotvec_to_matrix(r, get_threads(), True), (-1, 3, 3))


def matrix_to_rotvec(R):
    """log: (n, 3, 3) matrices -> rotation vectors of length <= π."""
    R = _rows(R, 9, "R")
    return _result(_rotkit.matrix_to_rotvec(R, get_threads(), True), (-1, 3))


def multiply(a, b, order="wxyz", normalize=False):
    """a_i ⊗ b_i (Hamilton product; R(a ⊗ b) = R(a) R(b))."""
    a, b = _rows(a, 4, "a"), _rows(b, 4, "b")
    return _result(_rotkit.multiply(a, b, order, normalize, get_threads(), True), (-1, 4))


def rotate(q, v, order="wxyz", normalize=False):
    """R(q_i) v_i for (n, 4) quaternions and (n, 3) vectors."""
    q, v = _rows(q, 4, "q"), _rows(v, 3, "v")
    return _result(_rotkit.rotate(q, order, v, normalize, get_threads(), True), (-1, 3))


def slerp(q0, q1, t, order="wxyz", normalize=False):
    """UnitQuaternion::slerp(q0_i, q1_i, t) along the shorter arc; `t` a float for every
    element, or an (n,) array of one time per element."""
    q0, q1 = _rows(q0, 4, "q0"), _rows(q1, 4, "q1")
    if np.ndim(t) == 0:
        return _result(_rotkit.slerp(q0, q1, order, float(t), normalize, get_threads(), True), (-1, 4))
    t = _rows(t, 1, "t")
    return _result(_rotkit.slerp_at(q0, q1, t, order, normalize, True), (-1, 4))


def normalize_quat(q):
    """q / ‖q‖ per element (scaled: exact for huge and tiny norms); zero and non-finite
    quaternions are refused (status)."""
    q = _rows(q, 4, "q")
    return _result(_rotkit.normalize_quat(q, _core.threads(), True), (-1, 4))


# ---- Euler angles with every policy, the flags and the alternate solution -----------------
def euler_solutions(x, seq, input="wxyz", policy="zero_first", normalize=False, degrees=False):
    """Euler angles of rotations given as (n, 4) quaternions (input="wxyz" or "xyzw") or
    (n, 3, 3) matrices (input="matrix"), with the gimbal-lock flag and the alternate
    solution: (α + π, π − β, γ + π) for Tait–Bryan, (α + π, −β, γ + π) for proper Euler, outer
    angles wrapped to (−π, π]; at gimbal lock, the other policy's solution (CONVENTIONS §2).
    Accepts a rotkit.Rotation too. Refused elements are NaN with their status."""
    from ._rotation import Rotation
    if isinstance(x, Rotation):
        x, input = x._quat, "xyzw"
    rows = _rows(x, 9 if input == "matrix" else 4, "x")
    angles, alternate, status, lock, _ = _rotkit.euler_solutions(rows, input, seq, _policy(policy), normalize)
    if degrees:
        angles, alternate = _core.rad2deg(angles), _core.rad2deg(alternate)
    return EulerSolutions(angles, lock.astype(bool), alternate, status)


def nearest_rotation(M, return_status=False):
    """The rotation nearest to each matrix M (3, 3) or (n, 3, 3) in the Frobenius norm (the
    orthogonal polar factor, RotationMatrix::nearest): the explicit repair for matrices that
    from_matrix refuses. Raises NotARotation (the library's message) for a zero,
    rank-deficient or reflecting matrix, unless return_status: then a BatchResult."""
    m = np.asarray(M, dtype=np.float64)
    rows = _rows(m, 9, "M")
    res = _rotkit.nearest_rotation(rows, True)
    if return_status:
        return _result(res, (-1, 3, 3))
    if res[3]:
        first, invalid = res[5], res[3]
        if res[1][first] == STATUS_CODES["non_finite"]:
            # the conversion engine's message for the status, naming the entry (as from_matrix's)
            _core.raise_first_invalid(res, rows, "matrix", "M")
        more = f" ({invalid} of the elements are refused)" if invalid > 1 else ""
        try:
            _rotkit.nearest_rotation_message(np.ascontiguousarray(rows[first]))
        except _core.InvalidInput as e:
            raise type(e)(f"M[{first}]: {e}{more}") from None
        raise AssertionError(f"M[{first}] was refused by the batch call but not by RotationMatrix::nearest")
    out = res[0].reshape(-1, 3, 3)
    return out[0] if m.ndim == 2 else out


# ---- Euler rates (euler_rates.hpp), every sequence, body (w_B) or fixed (w_A) frame ----------
RATE_LOCK_TOLERANCE = _rotkit.euler_rate_lock_tolerance
GIMBAL_LOCK_TOLERANCE = _rotkit.gimbal_lock_tolerance


def _frame(frame):
    if frame not in ("body", "fixed"):
        raise _core.InvalidInput(f'frame must be "body" (w_B, the moving frame) or "fixed" (w_A), got {frame!r}')
    return frame


def _raise_rate_error(res, seq, a, v, frame, inverse, tol):
    """Raises the scalar API's exception (type and message) for the first refused element."""
    first, invalid = res[5], res[3]
    more = f" ({invalid} of the elements are refused)" if invalid > 1 else ""
    try:
        _rotkit.euler_rates_message(seq, np.ascontiguousarray(a[first]), np.ascontiguousarray(v[first]), frame,
                                    inverse, tol)
    except (_core.InvalidInput, _core.SingularConfiguration) as e:
        raise type(e)(f"element {first}: {e}{more}") from None
    raise AssertionError(f"element {first} was refused by the batch call but not by the scalar API")


def angular_velocity_from_euler_rates(seq, angles, rates, frame="body"):
    """w = E(Θ) Θ̇ (rad/s) for (n, 3) angles (rad) and rates (rad/s): w_B in the moving
    frame (frame="body", what a body-mounted gyro measures) or w_A in the fixed frame.
    Defined everywhere; NaN/Inf raise NonFiniteInput, a result beyond the largest double
    InvalidInput (the library's messages)."""
    a, r = _rows(angles, 3, "angles"), _rows(rates, 3, "rates")
    res = _rotkit.euler_rates(seq, a, r, _frame(frame), False, 0.0, True)
    if res[3]:
        _raise_rate_error(res, seq, a, r, frame, False, 0.0)
    return res[0].reshape(np.shape(angles))


def euler_rates_from_angular_velocity(seq, angles, w, frame="body", tol=None, return_status=False):
    """Θ̇ = E(Θ)⁻¹ w (rad/s). Within `tol` (radians; default RATE_LOCK_TOLERANCE) of gimbal
    lock the map is singular: raises SingularConfiguration with the library's message (distance
    to the lock, tolerance, alternatives), or with return_status a BatchResult whose refused
    elements are NaN with status STATUS_CODES["singular"] (STATUS_CODES["overflow"] where the
    rates overflow).
    `tol` (radians) must be finite and >= 0 (InvalidInput otherwise)."""
    tol = RATE_LOCK_TOLERANCE if tol is None else float(tol)
    a, v = _rows(angles, 3, "angles"), _rows(w, 3, "w")
    res = _rotkit.euler_rates(seq, a, v, _frame(frame), True, tol, True)
    if return_status:
        return _result(res, (-1, 3))
    if res[3]:
        _raise_rate_error(res, seq, a, v, frame, True, tol)
    return res[0].reshape(np.shape(angles))


# ---- the estimators with their reports (mean.hpp, alignment.hpp) ------------------------------
MeanResult = namedtuple("MeanResult", "q_mean unique relative_gap")
MeanResult.__doc__ = """The chordal L2 mean (4,) in the order asked for, canonical (w >= 0); whether it is
unique (the top eigenvalue of Σ w_i q_i q_iᵀ is simple beyond MEAN_UNIQUENESS_TOLERANCE, relative);
the relative gap (λ1 − λ2)/λ1."""


def mean(q, weights=None, order="wxyz"):
    """The weighted chordal L2 mean of (n, 4) unit quaternions (chordal_mean, mean.hpp) with its
    uniqueness report (rotkit.Rotation.mean returns the rotation only, as scipy)."""
    q = _rows(q, 4, "q")
    if order == "wxyz":
        q = np.ascontiguousarray(np.roll(q, -1, axis=1))
    elif order != "xyzw":
        raise _core.InvalidInput(f'order must be "wxyz" or "xyzw", got {order!r}')
    w = np.empty(0) if weights is None else np.ascontiguousarray(weights, dtype=np.float64)
    m, unique, gap = _rotkit.chordal_mean(q, w)
    m = m[0]
    return MeanResult(np.roll(m, 1) if order == "wxyz" else m, bool(unique), float(gap))


AlignResult = namedtuple("AlignResult", "q rssd sensitivity")
AlignResult.__doc__ = """The rotation q_AB (4,) in the order asked for (a_A ≈ R(q_AB) b_B), the root of the
weighted sum of squared residuals, and scipy's sensitivity matrix (3, 3) (None with exact_primary)."""


def _quat_out(q, order):
    if order == "wxyz":
        return np.ascontiguousarray(np.roll(q, 1, axis=-1))
    if order != "xyzw":
        raise _core.InvalidInput(f'order must be "wxyz" or "xyzw", got {order!r}')
    return q


def align_vectors(a, b, weights=None, exact_primary=False, order="wxyz"):
    """The rotation R_AB minimizing ½ Σ wᵢ ‖aᵢ − R bᵢ‖² (Wahba's problem, align_vectors in
    alignment.hpp: a_A ≈ R_AB b_B, as scipy's Rotation.align_vectors(a, b)) for (n, 3) vectors a
    (frame A) and b (frame B), n >= 2, and weights (n,) >= 0 (default 1). exact_primary=True
    matches the first pair exactly (R b̂₀ = â₀) and fits the rotation about it to the others
    (scipy >= 1.11's infinite first weight). Raises InvalidInput, with the library's message,
    when the pairs do not fix the rotation (all collinear, or a mirror image: det B < 0) or
    when the answer's estimated error exceeds ALIGNMENT_DEGENERACY_TOLERANCE rad."""
    a, b = _rows(a, 3, "a"), _rows(b, 3, "b")
    if weights is None:
        w = np.ones(a.shape[0])
    else:
        w = np.ascontiguousarray(np.asarray(weights, dtype=np.float64))
        if w.shape != (a.shape[0],):
            raise _core.InvalidInput(f"weights: expected shape ({a.shape[0]},) (one weight per pair), got shape "
                                     f"{w.shape}")
    q, rssd, sensitivity = _rotkit.align_vectors(a, b, w, bool(exact_primary))
    return AlignResult(_quat_out(q[0], order), float(rssd), sensitivity)


def triad(a, b, order="wxyz"):
    """The TRIAD rotation (triad, alignment.hpp) of two vector pairs, a (2, 3) in frame A and
    b (2, 3) in frame B: R_AB maps b[0] onto the direction of a[0] exactly and b[1] into the
    half-plane of a[1] about it (lengths ignored). Returns q_AB (4,). Raises InvalidInput for a
    zero vector or a collinear pair in either frame."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    for name, v in (("a", a), ("b", b)):
        if v.shape != (2, 3):
            raise _core.InvalidInput(f"{name}: expected shape (2, 3) (two vectors), got shape {v.shape}")
    q = _rotkit.triad(np.ascontiguousarray(a), np.ascontiguousarray(b))
    return _quat_out(q[0], order)


def shortest_rotation(from_B, to_A, order="wxyz"):
    """The smallest rotation q_AB taking the direction of from_B onto that of to_A
    (shortest_rotation, alignment.hpp; at exactly 180° the documented axis), for (3,) or (n, 3)
    vectors (as many of each): (4,) or (n, 4), canonical. Raises InvalidInput for a zero vector,
    NonFiniteInput for NaN/Inf."""
    f, t = _rows(from_B, 3, "from_B"), _rows(to_A, 3, "to_A")
    q = _quat_out(_rotkit.shortest_rotation(f, t), order)
    return q[0] if np.ndim(from_B) == 1 and np.ndim(to_A) == 1 else q


def random_quaternions(n, seed, order="wxyz"):
    """n Haar-uniform unit quaternions (canonical, w >= 0) of UniformRotationSampler(seed)
    (batch::random_quaternions): the C++ sampler's stream, to within the SIMD sine and cosine's
    rounding (a few ulp; bit for bit on the scalar tier). n is an integer >= 0 and seed one in
    [0, 2^64 − 1]; anything else raises TypeError (not an integer, or a bool) or InvalidInput
    (out of range)."""
    q = _rotkit.random_quats(n, seed, _core.threads())
    return np.ascontiguousarray(np.roll(q, 1, axis=1)) if order == "wxyz" else q


# ---- the SO(3) Lie tools (so3.hpp): Exp, Log, Jacobians, ⊕ / ⊖, on arrays ----------------------
LieResult = namedtuple("LieResult", "out jacobians status invalid first_invalid")
LieResult.__doc__ = """The result of a Lie call with return_status: out (n, ...) (NaN where refused), the
Jacobians asked for (a tuple of (n, 3, 3) arrays, possibly empty), status (n,) uint8 (STATUS_NAMES),
invalid (count of refused elements) and first_invalid (-1 if none)."""


def _lie(name, a, width_a, b=None, width_b=0, order="wxyz", normalize=False, jacobians=False,
         return_status=False, matrix_out=False, names=("a", "b")):
    """One so3.hpp operation per row of a (and b): the element axes broadcast as numpy's do
    (equal counts, or one of them 1; one with none gives none). `names` name the operands."""
    a = np.asarray(a, dtype=np.float64)
    rows_a = _rows(a, width_a, names[0])
    rows_b = _rows(b, width_b, names[1]) if width_b else np.empty((0, 1))
    out, J1, J2, status, invalid, first = _rotkit.so3(name, rows_a, rows_b, order, normalize, jacobians, False,
                                                      names[0], names[1])
    out = out.reshape((-1, 3, 3) if matrix_out else (-1, out.shape[1]))
    Js = tuple(J.reshape(-1, 3, 3) for J in (J1, J2) if J is not None)
    if return_status:
        return LieResult(out, Js, status, invalid, first)
    if invalid:
        # The library's exception and message for the first refused element: an operand the
        # library refuses is named with its own index (broadcast operands have one row).
        ia = 0 if rows_a.shape[0] == 1 else first
        ib = 0 if rows_b.shape[0] == 1 else first
        label_a, label_b = f"{names[0]}[{ia}]", f"{names[1]}[{ib}]"
        more = f" ({invalid} of the elements are refused)" if invalid > 1 else ""
        # A refused quaternion operand: the conversion engine's status and message (the text
        # every front end gives for that status: the measured norm and the remedy).
        for rows, width, label, i in ((rows_a, width_a, label_a, ia), (rows_b, width_b, label_b, ib)):
            if width == 4:
                code, _, message = _rotkit.element_message("quat-" + order, np.ascontiguousarray(rows[i]),
                                                           normalize)
                if code != _core.OK:
                    raise _core.EXCEPTION_OF_STATUS[code](f"{label}: {message}{more}")
        try:
            _rotkit.so3(name, rows_a[ia:ia + 1], rows_b[ib:ib + 1] if width_b else rows_b, order, normalize,
                        False, True, label_a, label_b)
        except (_core.InvalidInput, _core.SingularConfiguration) as e:
            message = str(e)
            if not message.startswith((label_a + ":", label_b + ":")):
                message = f"element {first}: {message}"
            raise type(e)(message + more) from None
    if a.ndim == 1 and (b is None or np.ndim(b) == 1):
        out, Js = out[0], tuple(J[0] for J in Js)
    return (out, *Js) if jacobians else out


def so3_exp(tau, order="wxyz", return_jacobian=False, return_status=False):
    """Exp(τ) = (cos(θ/2), sin(θ/2) τ/θ), θ = |τ| (radians), for (3,) or (n, 3) τ: unit quaternions
    (4,) or (n, 4), canonical. With return_jacobian also J_r(τ) (Exp(τ + δ) ≈ Exp(τ) Exp(J_r δ)).
    Raises NonFiniteInput for NaN/Inf, InvalidInput beyond the rotation-vector length limit."""
    return _lie("exp", tau, 3, order=order, jacobians=return_jacobian, return_status=return_status,
                names=("tau", ""))


def so3_log(q, order="wxyz", normalize=False, return_jacobian=False, return_status=False):
    """Log(q): rotation vectors (radians, |τ| <= π) of (4,) or (n, 4) unit quaternions. With
    return_jacobian also J_r(τ)⁻¹ (Log(q Exp(δ)) ≈ τ + J_r⁻¹ δ)."""
    return _lie("log", q, 4, order=order, normalize=normalize, jacobians=return_jacobian,
                return_status=return_status, names=("q", ""))


def right_jacobian(tau, return_status=False):
    """J_r(τ) = I − (1 − cos θ)/θ² S + (θ − sin θ)/θ³ S² (S = hat(τ)), (3, 3) or (n, 3, 3)."""
    return _lie("right_jacobian", tau, 3, return_status=return_status, matrix_out=True, names=("tau", ""))


def left_jacobian(tau, return_status=False):
    """J_l(τ) = J_r(−τ): Exp(τ + δ) ≈ Exp(J_l δ) Exp(τ)."""
    return _lie("left_jacobian", tau, 3, return_status=return_status, matrix_out=True, names=("tau", ""))


def right_jacobian_inverse(tau, return_status=False):
    """J_r(τ)⁻¹ = I + ½ S + (1/θ² − (1 + cos θ)/(2θ sin θ)) S². Raises SingularConfiguration
    for |τ| >= 2π (J_r is singular at 2π)."""
    return _lie("right_jacobian_inverse", tau, 3, return_status=return_status, matrix_out=True,
                names=("tau", ""))


def left_jacobian_inverse(tau, return_status=False):
    """J_l(τ)⁻¹ = I − ½ S + (1/θ² − (1 + cos θ)/(2θ sin θ)) S². Raises as right_jacobian_inverse."""
    return _lie("left_jacobian_inverse", tau, 3, return_status=return_status, matrix_out=True,
                names=("tau", ""))


def adjoint(q, order="wxyz", normalize=False):
    """Ad_q = R(q): q Exp(τ) q⁻¹ = Exp(Ad_q τ). (3, 3) or (n, 3, 3)."""
    return _lie("adjoint", q, 4, order=order, normalize=normalize, matrix_out=True, names=("q", ""))


def plus_right(q, tau, order="wxyz", normalize=False, return_jacobians=False, return_status=False):
    """q ⊕ τ = q Exp(τ), τ in q's body frame (radians). With return_jacobians also
    (J_out_q = Exp(τ)ᵀ, J_out_tau = J_r(τ))."""
    return _lie("plus_right", q, 4, tau, 3, order, normalize, return_jacobians, return_status, names=("q", "tau"))


def plus_left(q, tau, order="wxyz", normalize=False, return_jacobians=False, return_status=False):
    """τ ⊕ q = Exp(τ) q, τ in the fixed frame (radians). With return_jacobians also
    (J_out_q = I, J_out_tau = R(q)ᵀ J_r(τ))."""
    return _lie("plus_left", q, 4, tau, 3, order, normalize, return_jacobians, return_status, names=("q", "tau"))


def minus_right(q_Y, q_X, order="wxyz", normalize=False, return_jacobians=False, return_status=False):
    """q_Y ⊖ q_X = Log(q_X⁻¹ q_Y): the body-frame τ (|τ| <= π) with q_X ⊕ τ = q_Y. With
    return_jacobians also (J_tau_Y = J_r(τ)⁻¹, J_tau_X = −J_l(τ)⁻¹)."""
    return _lie("minus_right", q_Y, 4, q_X, 4, order, normalize, return_jacobians, return_status,
                names=("q_Y", "q_X"))


def minus_left(q_Y, q_X, order="wxyz", normalize=False, return_jacobians=False, return_status=False):
    """Log(q_Y q_X⁻¹): the fixed-frame τ (|τ| <= π) with Exp(τ) q_X = q_Y. With return_jacobians
    also (J_tau_Y = J_r(τ)⁻¹ R(q_X), J_tau_X = −J_r(τ)⁻¹ R(q_X))."""
    return _lie("minus_left", q_Y, 4, q_X, 4, order, normalize, return_jacobians, return_status,
                names=("q_Y", "q_X"))


# ---- drifted rotation matrices (RotationMatrix::from_drifted, rotation_matrix.hpp) -----------
DRIFT_TOLERANCE = _rotkit.drift_tolerance


def from_drifted(M, tol=DRIFT_TOLERANCE):
    """The rotations that matrices integrated or composed step by step have drifted from
    (RotationMatrix::from_drifted): each matrix M (3, 3) or (n, 3, 3) within
    ORTHONORMALITY_TOLERANCE of a rotation as it is, one whose defect is drift (max|MᵀM − I| <=
    tol, det > 0; default DRIFT_TOLERANCE) its nearest rotation; matrix_to_quat and the other
    raw functions stay strict. Raises NonFiniteInput for NaN/Inf, NotARotation (the library's
    message) for a reflection, a singular matrix or a defect beyond tol (use nearest_rotation
    for those known to be close)."""
    from ._arguments import _drifted_matrices
    m = _rows(M, 9, "M")
    out = _drifted_matrices(m, tol, "M").reshape(-1, 3, 3)
    return out[0] if np.ndim(M) == 2 else out
