"""The rules the Python layer applies come from the C++ library, not from copies of its own:
scipy's short Euler sequences (EulerSequence::padded, euler.hpp; CONVENTIONS §2) and Davenport
axes (davenport_padded_axes, davenport.hpp; §5), the status codes and the exception of each
refusal status (§6), and the tolerances the docstrings name."""
import inspect
import re
import warnings

import numpy as np
import pytest

import rotkit
from rotkit import _core
from scipy.spatial.transform import Rotation as SRotation

R = rotkit.Rotation
N = rotkit.native


def _quoted(s):
    """A sequence as the library's messages quote it (control bytes as \\xNN)."""
    return "".join(f"\\x{ord(c):02x}" if ord(c) < 0x20 or ord(c) == 0x7f else c for c in s)


def _short_strings(alphabet):
    return [a for a in alphabet] + [a + b for a in alphabet for b in alphabet]


@pytest.mark.parametrize("seq", _short_strings("xyzXYZw\n\0"))
def test_short_sequences_are_the_librarys_rule_and_message(seq):
    """Every 1- or 2-character string: a valid one gives scipy's rotation; a malformed one
    raises InvalidEulerSequence with the library's message about the string as given (never the
    3-letter string it would have been padded to), control characters escaped."""
    angles = [0.3, -1.1][:len(seq)]
    lower, upper = set("xyz"), set("XYZ")
    valid = (set(seq) <= lower or set(seq) <= upper) and (len(seq) == 1 or seq[0] != seq[1])
    if valid:
        ours, theirs = R.from_euler(seq, angles), SRotation.from_euler(seq, angles)
        np.testing.assert_allclose(ours.as_matrix(), theirs.as_matrix(), rtol=0, atol=4e-16)
        return
    with pytest.raises(rotkit.InvalidEulerSequence) as e:
        R.from_euler(seq, angles)
    msg = str(e.value)
    assert msg.startswith(f'rotkit::EulerSequence: "{_quoted(seq)}" is not an Euler sequence: '), msg
    assert "1 to 3 axis letters" in msg, msg


@pytest.mark.parametrize("seq", ["", "xyzx", "ZYXZY"])
def test_sequence_lengths_beyond_the_rule(seq):
    with pytest.raises(rotkit.InvalidEulerSequence,
                       match=rf'^rotkit::EulerSequence: "{seq}" is not an Euler sequence: it has {len(seq)} '
                             r"characters instead of 1 to 3\. A sequence here is 1 to 3 axis letters"):
        R.from_euler(seq, np.zeros(max(1, min(len(seq), 3))))


def test_one_davenport_axis_is_padded_by_the_library():
    """One axis stands for (n, m, n), m ⟂ n: any unit axis gives R_n(α); a zero axis is refused
    by the library as the first axis, without numpy's 0/0 on the way (no RuntimeWarning)."""
    rng = np.random.default_rng(41)
    axes = np.vstack([np.eye(3), -np.eye(3), rng.normal(size=(20, 3))])
    axes /= np.linalg.norm(axes, axis=1)[:, None]
    angles = rng.uniform(-3, 3, size=7)
    for n in axes:
        for order in ("i", "e"):
            r = R.from_davenport(n, order, angles)
            np.testing.assert_allclose(r.as_matrix(), R.from_rotvec(angles[:, None] * n).as_matrix(), rtol=0,
                                       atol=8e-16)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(rotkit.InvalidInput, match="the first axis is not a unit vector"):
            R.from_davenport([0.0, 0.0, 0.0], "i", 0.5)
        with pytest.raises(rotkit.NonFiniteInput, match="the first axis has a NaN or Inf component"):
            R.from_davenport([np.nan, 0.0, 1.0], "e", 0.5)


def test_status_codes_and_exceptions_come_from_the_library():
    names, codes = N.STATUS_NAMES, N.STATUS_CODES
    assert {v: k for k, v in names.items()} == codes
    assert set(_core.EXCEPTION_OF_STATUS) == set(names)
    expected = {"non_finite": rotkit.NonFiniteInput, "not_a_rotation": rotkit.NotARotation,
                "reflection": rotkit.NotARotation, "projection_failed": rotkit.NotARotation,
                "zero_quaternion": rotkit.InvalidQuaternion, "non_unit_quaternion": rotkit.InvalidQuaternion}
    for code, name in names.items():
        exc = _core.EXCEPTION_OF_STATUS[code]
        assert issubclass(exc, rotkit.InvalidInput)
        assert exc is expected.get(name, rotkit.InvalidInput), name
    # Each maps the refusals it is for, observed: NaN, a reflection, a zero quaternion.
    with pytest.raises(rotkit.NonFiniteInput):
        R.from_matrix(np.full((3, 3), np.nan))
    with pytest.raises(rotkit.NotARotation, match="reflection|det"):
        R.from_matrix(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(rotkit.InvalidQuaternion):
        R.from_quat([0.0, 0.0, 0.0, 0.0])


def _documented():
    """(name, docstring) of every public callable of rotkit.Rotation, Slerp, RotationSpline and
    rotkit.native, and of the modules."""
    out = [("rotkit.native", N.__doc__), ("rotkit", rotkit.__doc__)]
    for owner in (R, rotkit.Slerp, rotkit.RotationSpline):
        for name, f in inspect.getmembers(owner):
            if not name.startswith("__") and getattr(f, "__doc__", None):
                out.append((f"{owner.__name__}.{name}", f.__doc__))
    for name, f in inspect.getmembers(N, callable):
        if not name.startswith("_") and getattr(f, "__doc__", None) and getattr(f, "__module__", "") == N.__name__:
            out.append((f"native.{name}", f.__doc__))
    for name in ("BatchResult", "MeanResult", "AlignResult", "LieResult", "EulerSolutions"):
        out.append((f"native.{name}", getattr(N, name).__doc__))
    return out


# A tolerance of the library written as a number: "128 eps", "sqrt(eps)", "1 eps", the drift
# tolerance 1e-6. (scipy's own numbers, such as its 1e-7 gimbal-lock band, are scipy's to state.)
_LIBRARY_NUMBER = re.compile(r"\b\d+ eps\b|sqrt\(eps\)|\b1e-6\b")


def test_docstrings_name_the_librarys_tolerances_instead_of_restating_them():
    found = [(name, m.group()) for name, doc in _documented() for m in [_LIBRARY_NUMBER.search(doc)] if m]
    assert not found, found
    # The names they use exist, with the library's values.
    assert N.UNIT_NORM_TOLERANCE > 0 and N.ORTHONORMALITY_TOLERANCE > 0 and N.GIMBAL_LOCK_TOLERANCE > 0
    assert N.DAVENPORT_ORTHOGONALITY_TOLERANCE == N.ORTHONORMALITY_TOLERANCE
    assert N.DRIFT_TOLERANCE > N.ORTHONORMALITY_TOLERANCE
    assert N.MEAN_UNIQUENESS_TOLERANCE == N.ALIGNMENT_DEGENERACY_TOLERANCE == np.sqrt(np.finfo(float).eps)


def _canonical_by_rule(q):
    """CONVENTIONS §4, written out for the test: w > 0, or where w = 0 the first non-zero of
    (x, y, z) positive (−0.0 counts as zero)."""
    out = []
    for x, y, z, w in q:
        first = next((c for c in (x, y, z) if c != 0), 0.0)
        flip = w < 0 or (w == 0 and first < 0)
        out.append([-x, -y, -z, -w] if flip else [x, y, z, w])
    return np.array(out)


def test_canonical_sign_is_the_librarys():
    """as_quat(canonical=True) is batch::canonical_quat: every sign pattern of unit quaternions
    with zeros (signed zeros included) in every position, as a stack, one by one and scalar
    first; a quaternion made with normalize=False that is not unit is refused (named), as by
    every method that computes with it."""
    values = (0.0, -0.0, 0.6, -0.6, 0.8, -0.8, 1.0, -1.0)
    q = np.array([[x, y, z, w] for x in values for y in values for z in values for w in values])
    q = q[np.isclose(np.linalg.norm(q, axis=1), 1.0, rtol=0, atol=1e-15)]
    assert len(q) > 100
    r = R(q, normalize=False)
    expected = _canonical_by_rule(q)
    got = r.as_quat(canonical=True)
    assert np.array_equal(got, expected) and np.array_equal(np.signbit(got), np.signbit(expected))
    assert np.array_equal(r.as_quat(canonical=True, scalar_first=True), np.roll(expected, 1, axis=1))
    for i in (0, 7, len(q) - 1):
        assert np.array_equal(r[i].as_quat(canonical=True), expected[i])
    bad = R([[0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, -2.0]], normalize=False)
    with pytest.raises(rotkit.InvalidQuaternion, match=r"^quat\[1\]: the quaternion is not of unit norm: ‖q‖ = 2"):
        bad.as_quat(canonical=True)
    # Its binding checks threads as every binding does.
    from rotkit import _rotkit
    for bad, exc in ((-1, rotkit.InvalidInput), (2 ** 40, rotkit.InvalidInput), (1.5, TypeError), (True, TypeError)):
        with pytest.raises(exc, match=r"^threads must be an integer from 0 to \d+"):
            _rotkit.canonical_quat(q, "xyzw", bad)
