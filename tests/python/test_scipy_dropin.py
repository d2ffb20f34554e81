"""rotkit.Rotation, Slerp and RotationSpline as a drop-in for scipy 1.10's: every Rotation owns
its quaternions, bad arguments raise scipy's exception types, Slerp and RotationSpline carry
scipy's public attributes, from_matrix takes drifted direction-cosine matrices (and still
refuses the rest), and refused operands are named (CONVENTIONS §5a, §6; docs/python.md)."""
import copy
import re
import warnings

import numpy as np
import pytest
from scipy.interpolate import PPoly
from scipy.spatial.transform import RotationSpline as SRotationSpline

import rotkit
from conftest import SRotation, SSlerp, random_quats, same_rotation_quat

R = rotkit.Rotation
EPS = np.finfo(float).eps

KEYS = np.array([[0, 0, 0, 1.0], [0, 0, 1, 0], [1, 0, 0, 0], [0.5, 0.5, 0.5, 0.5], [0, 0.6, 0, 0.8]])
OTHER = R.from_quat([0, 1.0, 0, 0])


# ---- every Rotation owns its quaternions ---------------------------------------------------
# (name, how a part is taken from a stack of five): slices, integer and fancy indices, boolean
# masks, the ellipsis, iteration, copies and operations that return the same rotations.
TAKES = [
    ("slice", lambda r: r[0:2]), ("step slice", lambda r: r[::2]), ("negative slice", lambda r: r[-2:]),
    ("full slice", lambda r: r[:]), ("ellipsis", lambda r: r[...]), ("int", lambda r: r[0]),
    ("negative int", lambda r: r[-1]), ("numpy int", lambda r: r[np.int64(1)]), ("fancy", lambda r: r[[0, 2]]),
    ("fancy array", lambda r: r[np.array([1])]), ("bool mask", lambda r: r[np.array([True, False, True, False, True])]),
    ("iteration", lambda r: list(r)[0]), ("iteration last", lambda r: list(r)[-1]),
    ("copy", copy.copy), ("deepcopy", copy.deepcopy), ("power 1", lambda r: r ** 1),
    ("reduce", lambda r: r.reduce()), ("concatenate one", lambda r: R.concatenate([r])),
]


@pytest.mark.parametrize("name,take", TAKES, ids=[t[0] for t in TAKES])
def test_parts_do_not_change_when_the_parent_is_assigned(name, take):
    parent = R.from_quat(KEYS)
    part = take(parent)
    before = part.as_quat().copy()
    parent[0] = OTHER
    parent[:] = R.from_quat(np.roll(KEYS, 1, axis=1))  # every row changes
    np.testing.assert_array_equal(part.as_quat(), before, err_msg=name)


@pytest.mark.parametrize("name,take", TAKES, ids=[t[0] for t in TAKES])
def test_assigning_to_a_part_leaves_the_parent(name, take):
    parent = R.from_quat(KEYS)
    before = parent.as_quat().copy()
    part = take(parent)
    if part.single:
        pytest.skip("a single rotation takes no assignment")
    part[0] = OTHER
    np.testing.assert_array_equal(parent.as_quat(), before, err_msg=name)


def test_iteration_items_are_independent():
    parent = R.from_quat(KEYS)
    items = list(parent)
    items_before = [x.as_quat().copy() for x in items]
    parent[0] = OTHER
    for x, b in zip(items, items_before):
        np.testing.assert_array_equal(x.as_quat(), b)
    # scipy does the same: its parts are copies
    s = SRotation.from_quat(KEYS)
    s_one, s_slice = s[0], s[0:2]
    s[0] = SRotation.from_quat([0, 1.0, 0, 0])
    np.testing.assert_array_equal(s_one.as_quat(), R.from_quat(KEYS)[0].as_quat())
    np.testing.assert_array_equal(s_slice.as_quat(), R.from_quat(KEYS)[0:2].as_quat())


# Constructions from a caller's array, for a stack and a single element; then the caller
# changes the array: the Rotation must not change.
INPUTS = [
    ("from_quat", lambda a: R.from_quat(a), lambda: random_quats(4, 3)),
    ("constructor", lambda a: R(a), lambda: random_quats(4, 3)),
    ("constructor normalize=False", lambda a: R(a, normalize=False),
     lambda: R.from_quat(random_quats(4, 3)).as_quat()),
    ("from_quat scalar_first", lambda a: R.from_quat(a, scalar_first=True), lambda: random_quats(4, 3)),
    ("from_matrix", lambda a: R.from_matrix(a), lambda: R.from_quat(random_quats(4, 3)).as_matrix()),
    ("from_rotvec", lambda a: R.from_rotvec(a), lambda: np.random.default_rng(1).normal(size=(4, 3))),
    ("from_mrp", lambda a: R.from_mrp(a), lambda: np.random.default_rng(2).normal(size=(4, 3))),
    ("from_euler", lambda a: R.from_euler("ZYX", a), lambda: np.random.default_rng(3).normal(size=(4, 3))),
]


@pytest.mark.parametrize("name,make,data", INPUTS, ids=[i[0] for i in INPUTS])
@pytest.mark.parametrize("single", [False, True])
def test_the_callers_array_is_not_kept(name, make, data, single):
    a = data()
    if single:
        a = np.ascontiguousarray(a[0])
    r = make(a)
    before = r.as_quat().copy()
    a[...] = 0.25
    np.testing.assert_array_equal(r.as_quat(), before, err_msg=name)


def test_concatenate_and_outputs_are_copies():
    a, b = R.from_quat(KEYS[:2]), R.from_quat(KEYS[2:])
    both = R.concatenate([a, b])
    before = both.as_quat().copy()
    a[0] = OTHER
    b[0] = OTHER
    np.testing.assert_array_equal(both.as_quat(), before)
    both[1] = OTHER
    np.testing.assert_array_equal(a.as_quat()[1], KEYS[1])
    # The outputs are the caller's to change: stack and single (the C fast path).
    for r in (R.from_quat(KEYS), R.from_quat(KEYS[3])):
        kept = r.as_quat().copy()
        for out in (r.as_quat(), r.as_quat(canonical=True), r.as_matrix(), r.as_rotvec(), r.as_mrp(),
                    r.as_euler("xyz")):
            out[...] = 7.0
        np.testing.assert_array_equal(r.as_quat(), kept)


def test_slerp_and_spline_keep_their_own_keys():
    times = np.array([0.0, 1.0, 2.0, 3.0, 4.0])
    keys = R.from_quat(KEYS)
    s, sp = rotkit.Slerp(times, keys), rotkit.RotationSpline(times, keys)
    at = np.linspace(0, 4, 9)
    s_before, sp_before = s(at).as_quat(), sp(at).as_quat()
    times[2] = 2.5
    keys[1] = OTHER
    np.testing.assert_array_equal(s(at).as_quat(), s_before)
    np.testing.assert_array_equal(sp(at).as_quat(), sp_before)
    assert s.times[2] == 2.0 and sp.times[2] == 2.0


# ---- scipy's exception types -----------------------------------------------------------------
def _stack(lib):
    return lib.from_quat(KEYS)


SPLINE_KEYS = random_quats(5, 7)  # (no key-to-key rotation of π: the spline is then unique)


def _spline(lib):
    return (rotkit.RotationSpline if lib is R else SRotationSpline)([0, 1, 2, 3, 4], lib.from_quat(SPLINE_KEYS))


def _slerp(lib):
    return (rotkit.Slerp if lib is R else SSlerp)([0, 1, 2, 3, 4], _stack(lib))


# (label, f(lib)): scipy's outcome (its exception type, or success) is the reference for each.
CASES = [
    # indexing
    ("r[None]", lambda L: _stack(L)[None]), ("r[True]", lambda L: _stack(L)[True]),
    ("r[False]", lambda L: _stack(L)[False]), ("r[2-D index]", lambda L: _stack(L)[np.array([[0, 1]])]),
    ("r[0, 1]", lambda L: _stack(L)[0, 1]), ("r[1.0]", lambda L: _stack(L)[1.0]),
    ("r['a']", lambda L: _stack(L)["a"]), ("r[5]", lambda L: _stack(L)[5]), ("r[...]", lambda L: _stack(L)[...]),
    ("r[np.int8(1)]", lambda L: _stack(L)[np.int8(1)]),
    ("r[None, 0]", lambda L: _stack(L)[None, 0]), ("single[0]", lambda L: _stack(L)[0][0]),
    ("len(single)", lambda L: len(_stack(L)[0])), ("iter(single)", lambda L: list(_stack(L)[0])),
    ("r[1.0] = x", lambda L: _stack(L).__setitem__(1.0, _stack(L)[0])),
    ("r[0] = 'a'", lambda L: _stack(L).__setitem__(0, "a")),
    ("r[0] = quat", lambda L: _stack(L).__setitem__(0, [0, 0, 0, 1.0])),
    # random and identity: numpy's size rules
    ("random(2.5)", lambda L: L.random(2.5)), ("random(2.0)", lambda L: L.random(2.0)),
    ("random(np.float64(2))", lambda L: L.random(np.float64(2))), ("random('a')", lambda L: L.random("a")),
    ("random('2')", lambda L: L.random("2")), ("random([2])", lambda L: L.random([2])),
    ("random(True)", lambda L: L.random(True)), ("random(1e19)", lambda L: L.random(1e19)),
    ("random(10**19)", lambda L: L.random(10 ** 19)), ("random(-1)", lambda L: L.random(-1)),
    ("random(np.int64(3))", lambda L: L.random(np.int64(3))), ("random(0)", lambda L: L.random(0)),
    ("random(3, random_state='a')", lambda L: L.random(3, random_state="a")),
    ("identity(2.5)", lambda L: L.identity(2.5)), ("identity('a')", lambda L: L.identity("a")),
    ("identity(-1)", lambda L: L.identity(-1)), ("identity(np.int64(2))", lambda L: L.identity(np.int64(2))),
    # Euler sequences that are no str, or malformed ones
    ("as_euler(123)", lambda L: _stack(L).as_euler(123)), ("as_euler(None)", lambda L: _stack(L).as_euler(None)),
    ("as_euler(b'xyz')", lambda L: _stack(L).as_euler(b"xyz")),
    ("as_euler(['x','y','z'])", lambda L: _stack(L).as_euler(["x", "y", "z"])),
    ("single.as_euler(123)", lambda L: _stack(L)[0].as_euler(123)),
    ("single.as_euler(b'xyz')", lambda L: _stack(L)[0].as_euler(b"xyz")),
    ("as_euler('xy')", lambda L: _stack(L).as_euler("xy")), ("as_euler('xyzx')", lambda L: _stack(L).as_euler("xyzx")),
    ("as_euler('xxz')", lambda L: _stack(L).as_euler("xxz")), ("as_euler('xYz')", lambda L: _stack(L).as_euler("xYz")),
    ("as_euler('abc')", lambda L: _stack(L).as_euler("abc")), ("as_euler('')", lambda L: _stack(L).as_euler("")),
    ("from_euler(123, .)", lambda L: L.from_euler(123, [1, 2, 3])),
    ("from_euler(None, .)", lambda L: L.from_euler(None, [1, 2, 3])),
    ("from_euler(b'xyz', .)", lambda L: L.from_euler(b"xyz", [1, 2, 3])),
    ("from_euler(['x','y','z'], .)", lambda L: L.from_euler(["x", "y", "z"], [1, 2, 3])),
    ("from_euler('xyzx', .)", lambda L: L.from_euler("xyzx", [1, 2, 3, 4])),
    ("from_euler('', .)", lambda L: L.from_euler("", [])),
    ("from_euler('xxz', .)", lambda L: L.from_euler("xxz", [1, 2, 3])),
    ("from_euler('xy', 3 angles)", lambda L: L.from_euler("xy", [1, 2, 3])),
    # other arguments
    ("from_quat(None)", lambda L: L.from_quat(None)), ("from_quat('abcd')", lambda L: L.from_quat("abcd")),
    ("from_matrix('a')", lambda L: L.from_matrix("a")), ("from_rotvec([1, 2])", lambda L: L.from_rotvec([1, 2])),
    ("apply([[1, 2]])", lambda L: _stack(L).apply([[1, 2]])),
    ("apply((4, 3))", lambda L: _stack(L).apply(np.ones((4, 3)))),
    ("r * 2", lambda L: _stack(L) * 2), ("r ** 'a'", lambda L: _stack(L) ** "a"),
    ("mean(weights='a')", lambda L: _stack(L).mean(weights="a")),
    ("concatenate([r, 1])", lambda L: L.concatenate([_stack(L), 1])),
    # Slerp and RotationSpline calls
    ("slerp(None)", lambda L: _slerp(L)(None)), ("slerp([None])", lambda L: _slerp(L)([None])),
    ("slerp([[0.5]])", lambda L: _slerp(L)([[0.5]])), ("slerp(5)", lambda L: _slerp(L)(5)),
    ("slerp(np.array(0.5, object))", lambda L: _slerp(L)(np.array([0.5], dtype=object))),
    ("Slerp(1 key)", lambda L: (rotkit.Slerp if L is R else SSlerp)([0], _stack(L)[:1])),
    ("Slerp(single)", lambda L: (rotkit.Slerp if L is R else SSlerp)([0], _stack(L)[0])),
    ("Slerp(unsorted)", lambda L: (rotkit.Slerp if L is R else SSlerp)([0, 2, 1, 3, 4], _stack(L))),
    ("spline(t, order=1.0)", lambda L: _spline(L)(0.5, order=1.0)),
    ("spline(t, order=True)", lambda L: _spline(L)(0.5, order=True)),
    ("spline(t, order=np.int64(2))", lambda L: _spline(L)(0.5, order=np.int64(2))),
    ("spline(t, order=2.0)", lambda L: _spline(L)([0.5, 1.5], order=2.0)),
    ("spline(t, order=1.5)", lambda L: _spline(L)(0.5, order=1.5)),
    ("spline(t, order='1')", lambda L: _spline(L)(0.5, order="1")),
    ("spline(t, order=3)", lambda L: _spline(L)(0.5, order=3)),
    ("spline(t, order=None)", lambda L: _spline(L)(0.5, order=None)),
    ("spline([[0.5]])", lambda L: _spline(L)([[0.5]])),
]


def _outcome(f, lib):
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            f(lib)
    except Exception as e:  # noqa: BLE001 (the type is what is compared)
        return e
    return None


@pytest.mark.parametrize("label,f", CASES, ids=[c[0] for c in CASES])
def test_same_exception_type_as_scipy(label, f):
    theirs, ours = _outcome(f, SRotation), _outcome(f, R)
    if theirs is None:
        assert ours is None, f"{label}: scipy accepts it, rotkit raises {type(ours).__name__}: {ours}"
        return
    assert ours is not None, f"{label}: scipy raises {type(theirs).__name__}, rotkit accepts it"
    assert isinstance(ours, type(theirs)), (f"{label}: scipy raises {type(theirs).__name__}, rotkit "
                                            f"{type(ours).__name__}: {ours}")
    # a TypeError is not also a ValueError and the reverse: the type a caller catches is scipy's
    for base in (TypeError, ValueError, IndexError):
        assert isinstance(ours, base) == isinstance(theirs, base), (label, type(ours), type(theirs))


def test_empty_selections_are_empty_stacks():
    # a documented difference: scipy 1.10 has no empty Rotation and refuses these
    r = R.from_quat(KEYS)
    for part in (r[2:2], r[[]], r[np.zeros(5, bool)]):
        assert not part.single and len(part) == 0 and part.as_quat().shape == (0, 4)


def test_messages_of_the_new_refusals():
    r = R.from_quat(KEYS)
    with pytest.raises(ValueError, match=r"shape \(4,\) or \(N x 4\), got \(1, 5, 4\)"):
        r[None]
    with pytest.raises(TypeError, match="num must be an integer number of rotations .* got float 1e\\+19"):
        R.random(1e19)
    with pytest.raises(TypeError, match="got the bool True"):
        R.random(True)
    with pytest.raises(ValueError, match="negative dimensions are not allowed: num = -1"):
        R.random(-1)
    with pytest.raises(ValueError, match="Maximum allowed dimension exceeded"):
        R.random(2 ** 62)
    with pytest.raises(TypeError, match="seq must be a str of 3 axis letters .* got int"):
        r.as_euler(123)
    with pytest.raises(TypeError, match="an interpolation time is None"):
        rotkit.Slerp([0, 1], r[:2])(None)
    # the power: rotkit's (scipy >= 1.11); a NaN or Inf power is named as such
    for n in (np.nan, np.inf, -np.inf):
        with pytest.raises(rotkit.NonFiniteInput, match=r"^the power n is -?(nan|inf); a finite power is required$"):
            r ** n
        with pytest.raises(rotkit.NonFiniteInput, match="the power n"):
            r[0] ** n
    assert same_rotation_quat((r ** np.float64(2)).as_quat(), (r * r).as_quat(), 1e-15)
    assert same_rotation_quat((r ** np.array(2.0)).as_quat(), (r * r).as_quat(), 1e-15)


def test_empty_keys_are_refused_at_construction():
    empty = R.from_quat(np.zeros((0, 4)))
    for cls in (rotkit.Slerp, rotkit.RotationSpline):
        with pytest.raises(ValueError, match="`rotations` must contain at least 2 rotations"):
            cls([], empty)
        with pytest.raises(ValueError, match="`rotations` must contain at least 2 rotations"):
            cls([0.0], R.from_quat(KEYS[:1]))


def test_spline_order_as_scipy_takes_it():
    sp, ssp = _spline(R), _spline(SRotation)
    t = np.linspace(-0.5, 4.5, 11)
    for order in (1.0, 2.0, True, np.int64(1), np.float64(2)):
        ours, theirs = sp(t, order=order), ssp(t, order=order)
        np.testing.assert_array_equal(ours, sp(t, order=int(order)))
        np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-8)
    assert isinstance(sp(0.5, order=0.0), R)


# ---- scipy 1.10's attributes of Slerp and RotationSpline -----------------------------------------
def _public(obj):
    return {a for a in dir(obj) if not a.startswith("_")}


TIMES = [[0, 1, 2, 4, 7], np.array([0.0, 0.5, 2.0, 2.5, 3.0]), np.array([0, 1, 2, 4, 7], dtype=np.int32),
         np.array([0, 1, 2, 3, 4], dtype=np.float32)]


@pytest.mark.parametrize("times", TIMES, ids=["list of int", "float64", "int32", "float32"])
def test_slerp_attributes(times):
    q = random_quats(5, 11)
    ours, theirs = rotkit.Slerp(times, R.from_quat(q)), SSlerp(times, SRotation.from_quat(q))
    assert _public(ours) == _public(theirs) == {"times", "timedelta", "rotations", "rotvecs"}
    for name in ("times", "timedelta", "rotvecs"):
        a, b = getattr(ours, name), getattr(theirs, name)
        assert type(a) is type(b) and a.shape == b.shape and a.dtype == b.dtype, (name, a, b)
        np.testing.assert_allclose(a, b, rtol=0, atol=4 * EPS * np.pi, err_msg=name)
    assert ours.rotvecs.shape == (4, 3)
    assert isinstance(ours.rotations, R) and len(ours.rotations) == 5
    # rotvecs is the step from each key to the next: key_i * exp(rotvec_i) = key_{i+1}
    step = ours.rotations[:-1] * R.from_rotvec(ours.rotvecs)
    assert same_rotation_quat(step.as_quat(), ours.rotations[1:].as_quat(), 4e-16)


@pytest.mark.parametrize("n", [2, 3, 6])
def test_spline_attributes(n):
    q = random_quats(n, 12 + n)
    times = np.cumsum(np.random.default_rng(n).uniform(0.2, 2.0, n))
    ours, theirs = rotkit.RotationSpline(times, R.from_quat(q)), SRotationSpline(times, SRotation.from_quat(q))
    assert _public(ours) == _public(theirs) == {"times", "rotations", "interpolator", "MAX_ITER", "TOL"}
    assert (ours.MAX_ITER, ours.TOL) == (theirs.MAX_ITER, theirs.TOL) == (rotkit.RotationSpline.MAX_ITER, 1e-9)
    assert type(ours.times) is type(theirs.times) and ours.times.dtype == theirs.times.dtype
    np.testing.assert_array_equal(ours.times, theirs.times)
    ip, sip = ours.interpolator, theirs.interpolator
    assert isinstance(ip, PPoly) and type(ip) is type(sip)
    assert ip.c.shape == sip.c.shape == (4, n - 1, 3) and ip.c.dtype == sip.c.dtype
    np.testing.assert_array_equal(ip.x, sip.x)
    assert ip.extrapolate == sip.extrapolate and ip.axis == sip.axis
    assert np.all(ip.c[3] == 0)
    # scipy 1.10 stops its solve for the key rates at 1e-9 relative change (up to ~1e-6 off the
    # converged rates); rotkit solves to rounding
    np.testing.assert_allclose(ip.c, sip.c, rtol=0, atol=1e-5 * np.abs(sip.c).max())
    if n == 2:  # nothing to solve: the same cubic
        np.testing.assert_allclose(ip.c, sip.c, rtol=0, atol=16 * EPS * np.abs(sip.c).max())
    assert ours.interpolator is ip  # made once
    # rotkit's own cubics: the spline is rotations[k] * exp(θ_k(t)) with θ_k = interpolator(t)
    t = np.linspace(times[0], times[-1], 41)
    k = np.clip(np.searchsorted(times, t, side="right") - 1, 0, n - 2)
    from_ip = ours.rotations[k] * R.from_rotvec(ip(t))
    assert same_rotation_quat(from_ip.as_quat(), ours(t).as_quat(), 8 * EPS)
    # θ̇_k(t_k) is the body angular rate at key k (J_r(0) = I)
    np.testing.assert_allclose(ip.c[2], ours(times[:-1], 1), rtol=0, atol=8 * EPS * np.abs(ip.c[2]).max())


# ---- from_matrix: drift is repaired, anything else refused -----------------------------------------
def _integrated(steps, n=20, seed=5):
    """n direction-cosine matrices integrated over `steps` products of ~1e-3 rad each, never
    re-projected (an attitude integrator), and the exact rotations they stand for."""
    rng = np.random.default_rng(seed)
    M = R.random(n, random_state=seed).as_matrix()
    w = 1e-3 * rng.normal(size=(n, 3))
    step = R.from_rotvec(w).as_matrix()
    exact = R.random(n, random_state=seed) * R.from_rotvec(steps * w)
    for _ in range(steps):
        M = M @ step
    return M, exact


def _defect(M):
    return np.abs(np.swapaxes(M, -1, -2) @ M - np.eye(3)).max(axis=(-2, -1))


def test_from_matrix_takes_integrated_matrices():
    M, exact = _integrated(20000)
    defect = _defect(M)
    assert defect.max() > 128 * EPS  # the strict contract refuses them ...
    assert rotkit.native.matrix_to_quat(M, "xyzw").invalid > 0
    r = R.from_matrix(M)  # ... the scipy-compatible one takes them
    Q = r.as_matrix()
    assert _defect(Q).max() <= 4 * EPS
    np.testing.assert_allclose(Q, rotkit.native.nearest_rotation(M), rtol=0, atol=2 * EPS)
    assert np.all((r * exact.inv()).magnitude() <= 2e-12)  # the integration's own error, no more
    # scipy orthonormalizes its own way: the same rotation within the defect
    assert same_rotation_quat(r.as_quat(), SRotation.from_matrix(M).as_quat(), 4 * defect.max())
    # the fast path (one matrix) gives the same bits as the stack
    for i in range(len(M)):
        np.testing.assert_array_equal(R.from_matrix(M[i]).as_quat(), r.as_quat()[i])
        np.testing.assert_array_equal(R.from_matrix(M[i].tolist()).as_quat(), r.as_quat()[i])
    # rotations within 128 eps keep their bits (no projection): mixed in a stack
    good = R.random(3, random_state=1).as_matrix()
    mixed = R.from_matrix(np.concatenate([good, M[:2]]))
    np.testing.assert_array_equal(mixed.as_quat()[:3], rotkit.native.matrix_to_quat(good,
                                                                                     "xyzw").out)
    # rotkit.native: strict, with the drift path by name
    np.testing.assert_array_equal(rotkit.native.from_drifted(M), rotkit.native.nearest_rotation(M))
    np.testing.assert_array_equal(rotkit.native.from_drifted(good), good)
    assert rotkit.native.DRIFT_TOLERANCE == rotkit._rotation.DRIFT_TOLERANCE == 1e-6


def _perturbed(defect, seed, sign=1.0):
    """Q (I + S) for a random rotation Q and symmetric S: max|MᵀM − I| of about `defect`."""
    rng = np.random.default_rng(seed)
    Q = R.random(random_state=seed).as_matrix()
    S = rng.uniform(-1, 1, (3, 3))
    S = S + S.T
    S /= np.abs(S).max()
    return sign * Q @ (np.eye(3) + 0.5 * defect * S)


@pytest.mark.parametrize("seed", range(5))
def test_from_matrix_drift_tolerance_boundary(seed):
    tol = rotkit.native.DRIFT_TOLERANCE
    inside, outside = _perturbed(0.8 * tol, seed), _perturbed(1.25 * tol, seed)
    assert _defect(inside) <= tol < _defect(outside)
    for x in (inside, [inside], inside.tolist()):
        np.testing.assert_allclose(R.from_matrix(x).as_matrix().reshape(3, 3), rotkit.native.nearest_rotation(inside),
                                   rtol=0, atol=2 * EPS)
    for x in (outside, np.stack([np.eye(3), outside])):
        with pytest.raises(rotkit.NotARotation) as e:
            R.from_matrix(x)
        msg = str(e.value)
        assert msg.startswith(f"matrix[{0 if x.ndim == 2 else 1}]: the matrix is no rotation, nor a rotation drifted "
                              "by rounding: max|RᵀR − I| = 1.2"), msg
        assert "exceeds the drift tolerance 1e-06" in msg and "rotkit.native.nearest_rotation" in msg, msg
        with pytest.raises(rotkit.NotARotation, match="nor a rotation drifted by rounding"):
            rotkit.native.from_drifted(x)
    # a wider tolerance, given by name, takes it
    rotkit.native.from_drifted(outside, tol=2 * tol)
    with pytest.raises(ValueError, match="tol must be a number >= 0"):
        rotkit.native.from_drifted(outside, tol=np.nan)


GARBAGE = [
    ("scaled", np.diag([1.0, 1.0, 1.01]), "nor a rotation drifted by rounding"),
    ("sheared", np.array([[1, 1e-3, 0], [0, 1, 0], [0, 0, 1.0]]), "nor a rotation drifted by rounding"),
    ("five digits", np.round(R.from_rotvec([0.3, -1.2, 0.5]).as_matrix(), 5), "nor a rotation drifted by rounding"),
    ("ones", np.ones((3, 3)), "singular"),
    ("near-singular", np.diag([1.0, 1.0, 1e-3]), "nor a rotation drifted by rounding"),
    ("singular", np.diag([1.0, 1.0, 0.0]), "singular"),
    ("zero", np.zeros((3, 3)), "singular"),
    ("reflection", np.diag([1.0, 1.0, -1.0]), "reflection"),
    ("drifted reflection", None, "reflection"),
]


@pytest.mark.parametrize("name,M,reason", GARBAGE, ids=[g[0] for g in GARBAGE])
def test_from_matrix_still_refuses_what_is_no_rotation(name, M, reason):
    if M is None:
        M = _perturbed(1e-9, 3, sign=-1.0)
    with pytest.raises(rotkit.NotARotation, match=reason):
        R.from_matrix(M)
    with pytest.raises(rotkit.NotARotation, match=reason):
        R.from_matrix(np.stack([np.eye(3), M]))
    with pytest.raises(rotkit.NotARotation, match=reason):
        rotkit.native.from_drifted(M)


def test_from_matrix_non_finite_stays_non_finite():
    M = np.eye(3)
    M[2, 0] = np.nan
    drifted = _perturbed(1e-9, 1)
    for x, first in ((M, 0), (np.stack([drifted, M]), 1)):
        with pytest.raises(rotkit.NonFiniteInput, match=rf"matrix\[{first}\]: value 7 \(r31\) is NaN or Inf"):
            R.from_matrix(x)
    with pytest.raises(rotkit.NonFiniteInput, match=r"^M\[1\]: value 7 \(r31\) is NaN or Inf; finite values are required$"):
        rotkit.native.from_drifted(np.stack([drifted, M]))
    # the first refused matrix is named, whichever reason
    with pytest.raises(rotkit.NotARotation, match=r"matrix\[1\]: .*nor a rotation drifted"):
        R.from_matrix(np.stack([drifted, np.diag([1, 1, 1.01]), M]))


# ---- a non-unit quaternion (normalize=False) is named: operand, index, norm -----------------
GOOD = R.from_quat([0, 0, 0, 1.0])
BAD = R([0, 0, 0, 2.0], normalize=False)
GOODS = R.from_quat(KEYS[:3])
BADS = R(np.array([KEYS[0], KEYS[1], 2 * KEYS[2]]), normalize=False)

OPERANDS = [
    ("good * bad", lambda: GOOD * BAD, r"quat\[0\] of the right operand of \*"),
    ("bad * good", lambda: BAD * GOOD, r"quat\[0\] of the left operand of \*"),
    ("goods * bads", lambda: GOODS * BADS, r"quat\[2\] of the right operand of \*"),
    ("bads * goods", lambda: BADS * GOODS, r"quat\[2\] of the left operand of \*"),
    ("good * bads", lambda: GOOD * BADS, r"quat\[2\] of the right operand of \*"),
    ("bad * goods", lambda: BAD * GOODS, r"quat\[0\] of the left operand of \*"),
    ("bad.reduce(left=good)", lambda: BAD.reduce(left=GOOD), r"rotations\[0\]"),
    ("good.reduce(left=bads)", lambda: GOOD.reduce(left=BADS), r"left\[2\]"),
    ("good.reduce(right=bads)", lambda: GOOD.reduce(right=BADS), r"right\[2\]"),
    ("Slerp(bad last key)", lambda: rotkit.Slerp([0, 1, 2], BADS), r"quat\[2\] of `rotations`"),
    ("RotationSpline(bad last key)", lambda: rotkit.RotationSpline([0, 1, 2], BADS), r"quat\[2\] of `rotations`"),
    ("bad.apply", lambda: BAD.apply([1, 0, 0]), r"quat\[0\]"),
    ("bads.apply", lambda: BADS.apply(np.ones((3, 3))), r"quat\[2\]"),
]


@pytest.mark.parametrize("label,f,where", OPERANDS, ids=[o[0] for o in OPERANDS])
def test_non_unit_operand_is_named(label, f, where):
    with pytest.raises(rotkit.InvalidQuaternion) as e:
        f()
    msg = str(e.value)
    assert re.match(where + ": the quaternion is not of unit norm: ‖q‖ = 2, ", msg), msg
    assert "Pass normalize=True" in msg, msg
