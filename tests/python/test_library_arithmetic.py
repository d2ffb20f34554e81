"""The arithmetic of the Python layer is the library's: degrees scaled by numpy's rule
(batch::deg_to_rad_by_double_factor / rad_to_deg_by_double_factor, batch.hpp) on the fast
path (rotation_base.cpp) and the general path alike, giving np.deg2rad's / np.rad2deg's bits;
RotationSpline.interpolator's coefficients (RotationSpline::power_coefficients, spline.hpp),
bits unchanged; and the refusal messages of nearest_rotation, from_mrp and from_davenport
(the batch statuses and the library's message functions, CONVENTIONS §6)."""
import pathlib
import re
import warnings

import numpy as np
import pytest

import rotkit
from rotkit import _core, _rotkit

R = rotkit.Rotation
N = rotkit.native
SOURCE = pathlib.Path(__file__).resolve().parents[2]


def _same_bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


# Degrees where numpy's factor (π/180 rounded to double) and the correctly rounded product
# differ (30°, 60°, 120°: one ulp), exact cases, tiny, huge, signed zeros; and random ones.
_HARD = [30.0, 60.0, 120.0, -150.0, 90.0, 180.0, 0.1, 1e-300, 5e-324, 1e20, -0.0, 0.0, 359.999, 1e-7]


def _degrees(n=600, seed=3):
    rng = np.random.default_rng(seed)
    return np.concatenate([_HARD, rng.uniform(-720, 720, n)])


def test_degree_scaling_is_numpys_bit_for_bit():
    x = np.concatenate([_degrees(), [np.inf, -np.inf, 1e308, 1.7976931348623157e308]])
    assert _same_bits(_core.deg2rad(x), np.deg2rad(x))
    with np.errstate(over="ignore"):  # (1e308 rad overflows to Inf in degrees, silently in ours)
        assert _same_bits(_core.rad2deg(x), np.rad2deg(x))
    assert np.isnan(_core.deg2rad(np.array([np.nan]))).all()  # propagated, as numpy does
    for shape in [(), (3,), (4, 3), (2, 2, 3), (0, 3)]:
        v = np.full(shape, 30.0)
        assert _same_bits(_core.deg2rad(v), np.deg2rad(v))
    # a scalar gives a numpy float64, as np.deg2rad of a Python float
    assert type(_core.deg2rad(30.0)) is type(np.deg2rad(30.0))
    # not rotkit's own, correctly rounded conversion: 30° is one ulp below the double nearest π/6
    # (0x1.0c152382d7366p-1, what rotkit.deg_to_rad_linear gives)
    assert _core.deg2rad(30.0) == float.fromhex("0x1.0c152382d7365p-1")


def _rows3(seed=5):
    return _degrees(seed=seed)[:600].reshape(-1, 3)


def test_degrees_on_every_path_are_numpys_scaling():
    """degrees=True gives the same bits as the radians call on np.deg2rad's values, on the fast
    path (one rotation: a float64 array, a list) and the general path (stacks, short Euler
    sequences, Davenport angles), and the outputs are np.rad2deg of the radians outputs."""
    v = _rows3()
    assert _same_bits(R.from_rotvec(v, degrees=True).as_quat(), R.from_rotvec(np.deg2rad(v)).as_quat())
    for x in v[:60]:
        want = R.from_rotvec(np.deg2rad(x)).as_quat()
        assert _same_bits(R.from_rotvec(x, degrees=True).as_quat(), want)
        assert _same_bits(R.from_rotvec(list(x), degrees=True).as_quat(), want)
    for seq in ("ZYX", "xyz", "ZXZ"):
        assert _same_bits(R.from_euler(seq, v, degrees=True).as_quat(), R.from_euler(seq, np.deg2rad(v)).as_quat())
        for x in v[:40]:
            assert _same_bits(R.from_euler(seq, x, degrees=True).as_quat(), R.from_euler(seq, np.deg2rad(x)).as_quat())
    assert _same_bits(R.from_euler("z", v[:, 0], degrees=True).as_quat(),
                      R.from_euler("z", np.deg2rad(v[:, 0])).as_quat())
    axes = np.eye(3)[[2, 1, 0]]
    assert _same_bits(R.from_davenport(axes, "e", v, degrees=True).as_quat(),
                      R.from_davenport(axes, "e", np.deg2rad(v)).as_quat())

    rots = R.from_quat(np.random.default_rng(9).normal(size=(200, 4)))
    assert _same_bits(rots.as_rotvec(degrees=True), np.rad2deg(rots.as_rotvec()))
    for r in rots[:40]:
        assert _same_bits(r.as_rotvec(degrees=True), np.rad2deg(r.as_rotvec()))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # (no lock among these; the general path warns at one)
        for seq in ("ZYX", "zxz"):
            assert _same_bits(rots.as_euler(seq, degrees=True), np.rad2deg(rots.as_euler(seq)))
            for r in rots[:40]:
                assert _same_bits(r.as_euler(seq, degrees=True), np.rad2deg(r.as_euler(seq)))
        assert _same_bits(rots.as_davenport(axes, "e", degrees=True), np.rad2deg(rots.as_davenport(axes, "e")))
    s, s_deg = N.euler_solutions(rots, "ZYX"), N.euler_solutions(rots, "ZYX", degrees=True)
    assert _same_bits(s_deg.angles, np.rad2deg(s.angles)) and _same_bits(s_deg.alternate, np.rad2deg(s.alternate))
    # approx_equal's tolerance in degrees: np.deg2rad(atol); the boundary sits where numpy's does
    atol = 30.0
    edge = np.deg2rad(atol)
    for angle in (np.nextafter(edge, 0), edge):
        r = R.from_rotvec([0.0, 0.0, angle])
        assert r.approx_equal(R.identity(), atol=atol, degrees=True) == (r.magnitude() < edge)


def test_the_front_end_writes_no_degree_scaling_of_its_own():
    """Every degree scaling in python/ goes through the library's (no π/180, 180/π, numpy's
    deg2rad/rad2deg/radians/degrees in the front end's code)."""
    pattern = re.compile(r"np\.(deg2rad|rad2deg|radians|degrees)\(|math\.(radians|degrees)\(|"
                         r"pi(<double>\(\))?\s*/\s*180|180(\.0)?\s*/\s*(rotkit::)?(np\.|math\.)?pi")
    files = sorted((SOURCE / "python" / "rotkit").glob("*.py")) + sorted((SOURCE / "python" / "src").glob("*.cpp"))
    assert files
    offenders = [f"{f.name}:{i + 1}: {line.strip()}" for f in files
                 for i, line in enumerate(f.read_text().splitlines()) if pattern.search(line)]
    assert not offenders, offenders


# ---- RotationSpline.interpolator: RotationSpline::power_coefficients ---------------------------
_SPLINE_Q = np.array([[0.1, -0.2, 0.3, 0.9], [0.4, 0.1, -0.5, 0.6], [-0.3, 0.7, 0.2, 0.5], [0.0, 0.0, 0.6, 0.8]])
_SPLINE_T = np.array([0.0, 0.7, 2.0, 2.3])
# The coefficients c[0:3] of this spline as rotkit gave them before they moved into the library
# (float.hex), in PPoly's order (power, segment, component).
_SPLINE_C = [
    "-0x1.522006a530d56p+0", "0x1.2748271d8e952p+2", "0x1.c36a12571491ep-1", "0x1.5e3f76be3d99ap+1",
    "-0x1.c8c56d89ba563p-1", "0x1.2fb565a13e2c7p+1", "0x1.16b3e9dc00c9cp+3", "0x1.58e67a9fe3bd6p+3",
    "-0x1.8f6f04746dec7p+1", "0x1.d960094daac44p-1", "-0x1.9d65038fc79d8p+1", "-0x1.3bfd733cf4cc8p-1",
    "-0x1.1506750698065p+2", "0x1.3edcc2ec2b8a3p+0", "-0x1.5482258c1f14dp-1", "-0x1.4e717f0800f1fp+2",
    "-0x1.9de15ff311499p+2", "0x1.df52055883e84p+0", "0x1.dd92fe5235d53p-1", "0x1.4c39bc0cab03dp-3",
    "-0x1.75c0f38e40642p+1", "-0x1.f2b6f237350d7p-1", "0x1.5bbdde0a6584ep-1", "-0x1.7e5c39bdd74f5p+1",
    "-0x1.77cbaf773dafbp-1", "-0x1.5146746caf77dp+2", "0x1.cca2f20decd81p-1"]


def test_spline_interpolator_is_the_librarys_power_coefficients():
    pytest.importorskip("scipy.interpolate")
    sp = rotkit.RotationSpline(_SPLINE_T, R.from_quat(_SPLINE_Q))
    c = sp.interpolator.c
    assert c.shape == (4, 3, 3) and c.dtype == np.float64
    assert [float(x).hex() for x in c[:3].reshape(-1)] == _SPLINE_C
    assert not c[3].any()
    # the library's layout, unchanged by the PPoly
    assert _same_bits(c, _rotkit.Spline(_SPLINE_T, R.from_quat(_SPLINE_Q)._quat).power_coefficients())
    # and it is the spline's cubic: rotations[k] * exp(θ_k(t)) is the spline's rotation
    t = np.linspace(0.0, 2.3, 47)
    k = np.clip(np.searchsorted(_SPLINE_T, t, side="right") - 1, 0, 2)
    ours = R.from_quat(R.from_quat(_SPLINE_Q)[k].as_quat()) * R.from_rotvec(sp.interpolator(t))
    assert ((ours * sp(t).inv()).magnitude() < 1e-14).all()


# ---- refusal messages: the batch statuses and the library's message functions -----------------
def _message(exc_info):
    return str(exc_info.value)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("entry", [0, 4, 8])
def test_nearest_rotation_non_finite_message_is_the_conversion_engines(bad, entry):
    M = np.stack([np.eye(3), np.eye(3), np.eye(3)])
    M[1].reshape(-1)[entry] = bad
    M[2].reshape(-1)[entry] = bad
    with pytest.raises(rotkit.NonFiniteInput) as e:
        N.nearest_rotation(M)
    status, name, text = _rotkit.element_message("matrix", np.ascontiguousarray(M[1].reshape(-1)), False)
    assert name == "non_finite"
    assert _message(e) == f"M[1]: {text} (2 of the elements are refused)"
    assert f"value {entry + 1} (r" in text  # the entry, named by the library's table


@pytest.mark.parametrize("M", [np.zeros((3, 3)), np.diag([1.0, 1.0, 0.0]), np.diag([1.0, 1.0, -1.0])])
def test_nearest_rotation_refusal_message_is_the_scalar_apis(M):
    with pytest.raises(rotkit.NotARotation) as e:
        N.nearest_rotation(np.stack([np.eye(3), M]))
    with pytest.raises(rotkit.NotARotation) as lib:
        _rotkit.nearest_rotation_message(np.ascontiguousarray(M.reshape(-1)))
    assert _message(lib).startswith("rotkit::RotationMatrix::nearest: ")
    assert _message(e) == f"M[1]: {_message(lib)}"


@pytest.mark.parametrize("bad", [np.nan, np.inf])
@pytest.mark.parametrize("component", [0, 1, 2])
def test_from_mrp_non_finite_message_is_the_conversion_engines(bad, component):
    p = np.zeros((3, 3))
    p[2, component] = bad
    status, name, text = _rotkit.element_message("mrp", np.ascontiguousarray(p[2]), False)
    assert name == "non_finite" and f"(p{'xyz'[component]})" in text
    with pytest.raises(rotkit.NonFiniteInput) as e:
        R.from_mrp(p)
    assert _message(e) == f"mrp[2]: {text}"
    with pytest.raises(rotkit.NonFiniteInput) as e:  # the fast path hands a refusal to the general path
        R.from_mrp(p[2])
    assert _message(e) == f"mrp[0]: {text}"


@pytest.mark.parametrize("bad", [np.nan, -np.inf])
def test_from_davenport_non_finite_message_is_the_scalar_apis(bad):
    axes = np.eye(3)[[2, 1, 0]]
    angles = np.array([[0.1, 0.2, 0.3], [0.1, bad, 0.3], [bad, 0.0, 0.0]])
    with pytest.raises(rotkit.NonFiniteInput) as lib:
        _rotkit.davenport_message(np.ascontiguousarray(axes), False, np.ascontiguousarray(angles[1]))
    assert _message(lib).startswith("rotkit::davenport_to_quaternion: ")
    with pytest.raises(rotkit.NonFiniteInput) as e:
        R.from_davenport(axes, "e", angles)
    assert _message(e) == f"angles[1]: {_message(lib)} (2 of the elements are refused)"
    with pytest.raises(rotkit.NonFiniteInput) as e:  # one axis: the padded angles are the library's
        R.from_davenport(axes[0], "i", [0.5, bad])
    assert _message(e).startswith("angles[1]: rotkit::davenport_to_quaternion: ")


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_from_drifted_non_finite_message_is_the_conversion_engines(bad):
    """rotkit.native.from_drifted gives the same text as from_matrix (the conversion engine's,
    naming the entry) for a NaN/Inf matrix."""
    M = np.stack([np.eye(3), np.eye(3)])
    M[1, 2, 0] = bad
    _, name, text = _rotkit.element_message("matrix", np.ascontiguousarray(M[1].reshape(-1)), False)
    assert name == "non_finite" and "value 7 (r31)" in text
    with pytest.raises(rotkit.NonFiniteInput) as e:
        N.from_drifted(M)
    assert _message(e) == f"M[1]: {text}"
    with pytest.raises(rotkit.NonFiniteInput) as e:
        R.from_matrix(M)
    assert _message(e) == f"matrix[1]: {text}"
