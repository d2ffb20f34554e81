"""rotkit.native's argument checks (CONVENTIONS §5a arrays, §6 bad input): every integer that
reaches C++ is range-checked by the binding with a message naming the argument and its range;
every array has exactly the shape of one element or of a stack of them (nothing truncated or
reinterpreted); the two-operand Lie functions broadcast their element axes as numpy does (and
read no element of an empty operand); a refused quaternion operand is named with its index and
its measured norm."""
import os
import re
import subprocess
import sys

import numpy as np
import pytest

import rotkit
from rotkit import _rotkit
from rotkit import native as N

BAD_INTEGERS = [(-1, rotkit.InvalidInput), (2 ** 40, rotkit.InvalidInput), (2 ** 64, rotkit.InvalidInput),
                (-2 ** 70, rotkit.InvalidInput), (2.5, TypeError), (2.0, TypeError), (True, TypeError),
                ("2", TypeError), (None, TypeError)]


# ---- integers ----------------------------------------------------------------------------------
@pytest.mark.parametrize("value,exc", BAD_INTEGERS)
def test_set_threads_refuses_at_once(value, exc):
    before = rotkit.get_threads()
    with pytest.raises(exc, match=r"threads must be an integer from 0 to 4294967295 \(0 = every hardware thread\)"):
        rotkit.set_threads(value)
    assert rotkit.get_threads() == before
    assert N.quat_to_matrix([1.0, 0, 0, 0]).invalid == 0  # still usable


def test_set_threads_accepts_the_range_and_numpy_integers():
    before = rotkit.get_threads()
    try:
        for v in (0, 1, 2, np.int64(3), np.uint8(1), 2 ** 32 - 1):
            rotkit.set_threads(v)
            assert rotkit.get_threads() == int(v)
            assert type(rotkit.get_threads()) is int
            assert N.quat_to_matrix(np.tile([1.0, 0, 0, 0], (5, 1))).invalid == 0
    finally:
        rotkit.set_threads(before)


def _signature(fn):
    first = fn.__doc__.split("\n")[0]
    m = re.match(r"\w+\((.*)\) ->", first)
    return [tuple(p.split(": ")) for p in m.group(1).split(", ")] if m and m.group(1) else []


def _dummy(name, kind):
    if name == "kind":
        return "C"
    return {"str": "wxyz" if name == "order" else ("ZYX" if name == "seq" else "zero_first"), "bool": False,
            "float": 0.5}.get(kind.split(" ")[0], np.zeros(4))


def _integer_bindings():
    """Every compiled function with an integer parameter (found from the signatures, so a new
    binding is covered without editing this list)."""
    out = []
    for name in dir(_rotkit):
        fn = getattr(_rotkit, name)
        if callable(fn) and getattr(fn, "__doc__", None) and not isinstance(fn, type):
            params = _signature(fn)
            for i, (p, kind) in enumerate(params):
                if kind == "int":
                    out.append((name, params, i))
    return out


INTEGER_BINDINGS = _integer_bindings()


def test_every_integer_binding_is_found():
    names = {(n, params[i][0]) for n, params, i in INTEGER_BINDINGS}
    assert ("random_quats", "n") in names and ("random_quats", "seed") in names
    assert ("quat_to_matrix", "threads") in names and ("slerp_keys", "threads") in names
    assert ("point_group", "n") in names and ("point_group", "axis") in names
    assert len(names) >= 20


@pytest.mark.parametrize("binding", INTEGER_BINDINGS, ids=lambda b: f"{b[0]}.{b[1][b[2]][0]}")
def test_every_integer_argument_is_checked(binding):
    name, params, index = binding
    fn = getattr(_rotkit, name)

    def call(value):
        args = [_dummy(p, kind) for p, kind in params]
        for k, (p, kind) in enumerate(params):
            if kind == "int":
                args[k] = value if k == index else 1
        return fn(*args)

    what = params[index][0]
    pattern = rf"^{what} must be an integer from 0 to (\d+)"
    with pytest.raises(rotkit.InvalidInput, match=pattern) as e:
        call(-1)
    top = int(re.match(pattern, str(e.value)).group(1))
    assert top >= 2
    for value in (top + 1, 2 ** 64, 2 ** 64 + top, -2 ** 70, np.int64(-3)):
        with pytest.raises(rotkit.InvalidInput, match=pattern + rf".*, got {int(value)}$"):
            call(value)
    for value in (2.5, True, False, "2", None, 1j):
        with pytest.raises(TypeError, match=pattern):
            call(value)


@pytest.mark.parametrize("value,exc", BAD_INTEGERS)
def test_random_quaternions_n_and_seed(value, exc):
    # n = 2**40 is in range (an array of that size is addressable); what allocating 32 TiB does
    # is the allocator's business (numpy raises MemoryError, a sanitizer's allocator aborts).
    if value != 2 ** 40:
        with pytest.raises(exc, match=r"^n must be an integer from 0 to 288230376151711743"):
            N.random_quaternions(value, 0)
    if value == 2 ** 40:
        assert N.random_quaternions(3, value).shape == (3, 4)  # a seed like any other
        return
    with pytest.raises(exc, match=r"^seed must be an integer from 0 to 18446744073709551615"):
        N.random_quaternions(3, value)


def test_random_quaternions_accepts_the_whole_seed_range():
    for seed in (0, 2 ** 63, 2 ** 64 - 1, np.uint64(2 ** 64 - 1)):
        q = N.random_quaternions(np.int64(3), seed)
        assert q.shape == (3, 4)
    assert N.random_quaternions(0, 1).shape == (0, 4)


def test_threads_environment_variable_out_of_range_falls_back_to_one():
    env = dict(os.environ, ROTKIT_THREADS=str(2 ** 40))
    code = "import rotkit, numpy as np; print(rotkit.get_threads(), rotkit.native.quat_to_matrix([1.,0,0,0]).invalid)"
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["1", "0"]


# ---- shapes ------------------------------------------------------------------------------------
# (function, the array arguments in order as (name, width), a builder of the call)
Q1 = np.array([1.0, 0, 0, 0])
V1 = np.array([0.1, 0.2, 0.3])
M1 = np.eye(3)
ARRAY_CALLS = {
    "quat_to_matrix": (("q", 4), lambda q: N.quat_to_matrix(q)),
    "matrix_to_quat": (("R", 9), lambda R: N.matrix_to_quat(R)),
    "euler_to_matrix": (("angles", 3), lambda a: N.euler_to_matrix("ZYX", a)),
    "euler_to_quat": (("angles", 3), lambda a: N.euler_to_quat("ZYX", a)),
    "matrix_to_euler": (("R", 9), lambda R: N.matrix_to_euler(R, "ZYX")),
    "quat_to_euler": (("q", 4), lambda q: N.quat_to_euler(q, "ZYX")),
    "davenport_to_quat": (("angles", 3), lambda a: N.davenport_to_quat(np.eye(3)[[2, 1, 0]], a)),
    "quat_to_davenport": (("q", 4), lambda q: N.quat_to_davenport(q, np.eye(3)[[2, 1, 0]])),
    "rotvec_to_quat": (("r", 3), lambda r: N.rotvec_to_quat(r)),
    "quat_to_rotvec": (("q", 4), lambda q: N.quat_to_rotvec(q)),
    "rotvec_to_matrix": (("r", 3), lambda r: N.rotvec_to_matrix(r)),
    "matrix_to_rotvec": (("R", 9), lambda R: N.matrix_to_rotvec(R)),
    "multiply.a": (("a", 4), lambda a: N.multiply(a, Q1)),
    "multiply.b": (("b", 4), lambda b: N.multiply(Q1, b)),
    "rotate.q": (("q", 4), lambda q: N.rotate(q, V1)),
    "rotate.v": (("v", 3), lambda v: N.rotate(Q1, v)),
    "slerp.q0": (("q0", 4), lambda q: N.slerp(q, Q1, 0.5)),
    "slerp.q1": (("q1", 4), lambda q: N.slerp(Q1, q, 0.5)),
    "normalize_quat": (("q", 4), lambda q: N.normalize_quat(q)),
    "euler_solutions": (("x", 4), lambda q: N.euler_solutions(q, "ZYX")),
    "euler_solutions.matrix": (("x", 9), lambda R: N.euler_solutions(R, "ZYX", input="matrix")),
    "nearest_rotation": (("M", 9), lambda M: N.nearest_rotation(M)),
    "angular_velocity_from_euler_rates.angles": (("angles", 3), lambda a: N.angular_velocity_from_euler_rates("ZYX", a, V1)),
    "angular_velocity_from_euler_rates.rates": (("rates", 3), lambda r: N.angular_velocity_from_euler_rates("ZYX", V1, r)),
    "euler_rates_from_angular_velocity.w": (("w", 3), lambda w: N.euler_rates_from_angular_velocity("ZYX", V1, w)),
    "mean": (("q", 4), lambda q: N.mean(q)),
    "so3_exp": (("tau", 3), lambda t: N.so3_exp(t)),
    "so3_log": (("q", 4), lambda q: N.so3_log(q)),
    "right_jacobian": (("tau", 3), lambda t: N.right_jacobian(t)),
    "left_jacobian": (("tau", 3), lambda t: N.left_jacobian(t)),
    "right_jacobian_inverse": (("tau", 3), lambda t: N.right_jacobian_inverse(t)),
    "left_jacobian_inverse": (("tau", 3), lambda t: N.left_jacobian_inverse(t)),
    "adjoint": (("q", 4), lambda q: N.adjoint(q)),
    "plus_right.q": (("q", 4), lambda q: N.plus_right(q, V1)),
    "plus_right.tau": (("tau", 3), lambda t: N.plus_right(Q1, t)),
    "plus_left.q": (("q", 4), lambda q: N.plus_left(q, V1)),
    "plus_left.tau": (("tau", 3), lambda t: N.plus_left(Q1, t)),
    "minus_right.q_Y": (("q_Y", 4), lambda q: N.minus_right(q, Q1)),
    "minus_right.q_X": (("q_X", 4), lambda q: N.minus_right(Q1, q)),
    "minus_left.q_Y": (("q_Y", 4), lambda q: N.minus_left(q, Q1)),
    "minus_left.q_X": (("q_X", 4), lambda q: N.minus_left(Q1, q)),
    "align_vectors.a": (("a", 3), lambda a: N.align_vectors(a, np.eye(3))),
    "shortest_rotation.from_B": (("from_B", 3), lambda f: N.shortest_rotation(f, V1)),
    "shortest_rotation.to_A": (("to_A", 3), lambda t: N.shortest_rotation(V1, t)),
}
BAD_SHAPES = {3: [(0,), (2,), (6,), (9,), (2, 6), (2, 2), (1, 1, 3), (3, 3, 3), ()],
              4: [(0,), (3,), (8,), (12,), (2, 8), (2, 2), (1, 1, 4), ()],
              9: [(0,), (9,), (18,), (2, 9), (3,), (1, 1, 3, 3), (3, 3, 1), ()]}
GOOD_SHAPES = {3: [(3,), (0, 3), (1, 3), (5, 3)], 4: [(4,), (0, 4), (1, 4), (5, 4)],
               9: [(3, 3), (0, 3, 3), (1, 3, 3), (5, 3, 3)]}


def _valid(width, shape):
    if width == 4:
        return np.broadcast_to([1.0, 0, 0, 0], shape).copy()
    if width == 9:
        return np.broadcast_to(np.eye(3), shape).copy()
    return np.full(shape, 0.1)


@pytest.mark.parametrize("case", sorted(ARRAY_CALLS))
def test_every_array_argument_has_exact_shapes(case):
    (name, width), call = ARRAY_CALLS[case]
    expect = {3: r"\(3,\) or \(n, 3\)", 4: r"\(4,\) or \(n, 4\)", 9: r"\(3, 3\) or \(n, 3, 3\)"}[width]
    for shape in BAD_SHAPES[width]:
        x = np.zeros(shape) if np.prod(shape) else np.zeros(shape)
        with pytest.raises(rotkit.InvalidInput, match=rf"^{name}: expected shape {expect}, got shape "
                                                      rf"{re.escape(str(shape))}$"):
            call(x)
    for shape in GOOD_SHAPES[width]:
        try:
            call(_valid(width, shape))
        except (rotkit.InvalidInput, rotkit.SingularConfiguration) as e:
            # the library may refuse the values (too few pairs to align, ...); never the shape
            assert "expected shape" not in str(e), (case, shape, e)


def test_so3_exp_of_six_values_is_refused_not_truncated():
    # the reported cases: one quaternion for two vectors, four for (2, 6), IndexError for (0,)
    for shape in [(6,), (2, 6), (0,)]:
        with pytest.raises(rotkit.InvalidInput, match=r"^tau: expected shape \(3,\) or \(n, 3\)"):
            N.so3_exp(np.arange(float(np.prod(shape))).reshape(shape))
    with pytest.raises(rotkit.InvalidInput, match=r"^q: expected shape \(4,\) or \(n, 4\), got shape \(8,\)"):
        N.so3_log(np.r_[Q1, Q1])
    with pytest.raises(rotkit.InvalidInput, match=r"^q: expected shape \(4,\) or \(n, 4\), got shape \(8,\)"):
        N.adjoint(np.r_[Q1, Q1])


def test_davenport_axes_shape_and_message():
    with pytest.raises(rotkit.InvalidInput, match=r"^axes: expected shape \(3, 3\)"):
        N.davenport_to_quat(np.eye(3).ravel(), V1)
    with pytest.raises(rotkit.InvalidInput,
                       match=r"n1·n2 = 1 \(the angle between them is 0°, not 90°\)"):
        N.davenport_to_quat([[1, 0, 0], [1, 0, 0], [0, 0, 1]], V1)
    with pytest.raises(rotkit.InvalidInput, match=r"the angle between them is 180°, not 90°"):
        N.quat_to_davenport(Q1, [[1, 0, 0], [0, 1, 0], [0, -1, 0]])


# ---- the two-operand Lie functions: broadcasting, empty operands, operand names -----------------
rng = np.random.default_rng(5)
QS = rng.normal(size=(4, 4))
QS /= np.linalg.norm(QS, axis=1)[:, None]
TS = rng.normal(size=(4, 3))
TWO_OPERAND = {
    "plus_right": (N.plus_right, QS, TS, ("q", "tau")),
    "plus_left": (N.plus_left, QS, TS, ("q", "tau")),
    "minus_right": (N.minus_right, QS, QS[::-1].copy(), ("q_Y", "q_X")),
    "minus_left": (N.minus_left, QS, QS[::-1].copy(), ("q_Y", "q_X")),
}


@pytest.mark.parametrize("fname", sorted(TWO_OPERAND))
@pytest.mark.parametrize("na", [0, 1, 2, 3])
@pytest.mark.parametrize("nb", [0, 1, 2, 3])
@pytest.mark.parametrize("jac", [False, True])
def test_two_operand_broadcasting_follows_numpy(fname, na, nb, jac):
    f, A, B, _ = TWO_OPERAND[fname]
    a, b = A[:na], B[:nb]
    try:
        m = np.broadcast_shapes((na,), (nb,))[0]
    except ValueError:
        with pytest.raises(rotkit.InvalidInput, match=r"broadcast only when the counts are equal or one of them is 1"):
            f(a, b, return_jacobians=jac)
        return
    res = f(a, b, return_jacobians=jac, return_status=True)
    assert res.out.shape[0] == m and res.status.shape == (m,) and res.invalid == 0
    assert all(J.shape == (m, 3, 3) for J in res.jacobians) and len(res.jacobians) == (2 if jac else 0)
    for i in range(m):  # each element is the operation on its own (broadcast) operands
        one = f(a[0 if na == 1 else i], b[0 if nb == 1 else i], return_jacobians=jac)
        if jac:
            np.testing.assert_array_equal(res.out[i], one[0])
            np.testing.assert_array_equal(res.jacobians[0][i], one[1])
            np.testing.assert_array_equal(res.jacobians[1][i], one[2])
        else:
            np.testing.assert_array_equal(res.out[i], one)


def test_an_empty_operand_reads_nothing():
    # one element with none gives none (the reported cases read element 0 of the empty array)
    assert N.plus_left([1.0, 0, 0, 0], np.zeros((0, 3))).shape == (0, 4)
    q = np.array([[1.0, 0, 0, 0], [0, 1.0, 0, 0]])
    assert N.plus_right(q[2:], np.zeros(3)).shape == (0, 4)
    assert N.plus_right(q[1:], np.zeros(3)).tolist() == [[0, 1, 0, 0]]
    assert N.minus_right(q[:0], q[0]).shape == (0, 3)
    assert N.minus_left(q[0], q[:0], return_jacobians=True)[2].shape == (0, 3, 3)


@pytest.mark.parametrize("fname", sorted(TWO_OPERAND))
@pytest.mark.parametrize("position", [0, 1])
@pytest.mark.parametrize("n", [1, 3])
def test_a_non_unit_operand_is_named_with_its_index_and_norm(fname, position, n):
    f, A, B, names = TWO_OPERAND[fname]
    ops = [A[:n].copy(), B[:n].copy()]
    if position == 1 and B.shape[1] == 3:
        pytest.skip("tau has no norm condition")
    bad = n - 1
    ops[position][bad] *= 1.25
    with pytest.raises(rotkit.InvalidQuaternion,
                       match=rf"^{names[position]}\[{bad}\]: the quaternion is not of unit norm: ‖q‖ = 1\.25\d*, "
                             r".*Pass normalize=True"):
        f(*ops)
    ops[position][bad] = 0
    with pytest.raises(rotkit.InvalidQuaternion, match=rf"^{names[position]}\[{bad}\]: the quaternion is zero"):
        f(*ops)
    ops[position][bad] = np.nan
    with pytest.raises(rotkit.NonFiniteInput, match=rf"^{names[position]}\[{bad}\]: "):
        f(*ops)
    # broadcast: the bad operand has one row, the other three
    other = 1 - position
    ops = [A[:3].copy(), B[:3].copy()]
    ops[position] = ops[position][:1] * 2
    with pytest.raises(rotkit.InvalidQuaternion,
                       match=rf"^{names[position]}\[0\]: the quaternion is not of unit norm: ‖q‖ = 2, .*"
                             r"\(3 of the elements are refused\)"):
        f(*ops)
    assert other in (0, 1)


# ---- the Jacobians at huge |τ| (detail/kernels/so3.hpp, "Huge θ") -------------------------------
def _reference_jr(tau, sign):
    """I + sign a S + b S², in long double (x86's range: θ² is finite there)."""
    t = np.asarray(tau, dtype=np.longdouble)
    th = np.sqrt(np.sum(t * t))
    a = (1 - np.cos(th)) / (th * th)
    b = (th - np.sin(th)) / (th * th * th)
    S = np.array([[0, -t[2], t[1]], [t[2], 0, -t[0]], [-t[1], t[0], 0]], dtype=np.longdouble)
    return np.eye(3, dtype=np.longdouble) + sign * a * S + b * (np.outer(t, t) - th * th * np.eye(3))


@pytest.mark.skipif(np.finfo(np.longdouble).maxexp <= 1024, reason="long double has no wider range here")
@pytest.mark.parametrize("scale", [1e154, 1.5e154, 1e200, 1e300, 1e308, 2.0 ** 256, np.nextafter(2.0 ** 256, 0)])
def test_jacobians_at_huge_angles(scale):
    eps = np.finfo(float).eps
    for k in range(20):
        n = rng.normal(size=3)
        tau = (n / np.linalg.norm(n)) * scale
        for fn, sign in ((N.right_jacobian, -1), (N.left_jacobian, 1)):
            res = fn(tau, return_status=True)
            assert res.invalid == 0 and np.isfinite(res.out).all(), (tau, res.out)
            J = res.out[0]
            assert np.max(np.abs(J.astype(np.longdouble) - _reference_jr(tau, sign))) <= 8 * eps
    # about an axis: diag(1, sin θ/θ, sin θ/θ), each entry to its own relative accuracy
    tau = np.array([scale, 0, 0])
    J = N.right_jacobian(tau)
    th = np.longdouble(scale)
    assert J[0, 0] == 1 and J[0, 1] == J[1, 0] == J[0, 2] == J[2, 0] == 0
    # from 2^256 on (the huge-θ form) relative; below it the ordinary form, a few ε absolute
    atol = 0 if scale >= 2.0 ** 256 else 4 * eps
    np.testing.assert_allclose(J[1, 1], float(np.sin(th) / th), rtol=4 * eps, atol=atol)
    np.testing.assert_allclose(J[1, 2], float((1 - np.cos(th)) / th), rtol=4 * eps, atol=atol)
    q, Je = N.so3_exp(tau, return_jacobian=True)
    np.testing.assert_array_equal(Je, J)
    out, Jq, Jt = N.plus_right(np.array([1.0, 0, 0, 0]), tau, return_jacobians=True)
    np.testing.assert_array_equal(Jt, J)
    out, Jq, Jt = N.plus_left(np.array([1.0, 0, 0, 0]), tau, return_jacobians=True)
    np.testing.assert_array_equal(Jt, J)


def test_jacobian_beyond_the_largest_double():
    big = np.finfo(float).max
    J = N.right_jacobian([big, big, big])
    np.testing.assert_allclose(J, np.full((3, 3), 1 / 3), rtol=0, atol=4e-16)
