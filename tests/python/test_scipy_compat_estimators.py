"""mean, RotationSpline, align_vectors, random, from_mrp/as_mrp (on mean.hpp, spline.hpp,
alignment.hpp, random.hpp, rodrigues.hpp) against scipy 1.10 on the same inputs."""
import pickle

import numpy as np
import pytest

import rotkit
from conftest import SRotation, assert_same_array, random_quats, same_rotation_quat
from scipy.spatial.transform import RotationSpline as SSpline

R = rotkit.Rotation


# ---- mean ---------------------------------------------------------------------------------
def test_mean_against_scipy():
    q = random_quats(40, seed=21)
    w = np.random.default_rng(2).uniform(0, 3, size=40)
    a, b = R.from_quat(q), SRotation.from_quat(q)
    for kw in ({}, {"weights": w}, {"weights": list(w)}):
        m, n = a.mean(**kw), b.mean(**kw)
        assert m.single and n.single
        assert same_rotation_quat(m.as_quat(), n.as_quat(), 5e-15)
        assert m.as_quat()[3] >= 0  # canonical (mean.hpp)


@pytest.mark.parametrize("weights,exc,msg", [([1, 2], ValueError, "number of values equal"),
                                             ([[1, 2, 3]], ValueError, "1 dimensional"),
                                             ([1, -2, 3], ValueError, "non-negative")])
def test_mean_errors(weights, exc, msg):
    with pytest.raises(exc, match=msg):
        SRotation.identity(3).mean(weights=weights)
    with pytest.raises(exc, match=msg):
        R.identity(3).mean(weights=weights)


def test_weight_messages_are_the_library_ones():
    # The library checks the weights (mean.hpp, alignment.hpp): the message names the entry and
    # its value, for every position, and a NaN weight is NonFiniteInput.
    for i in range(3):
        w = [1.0, 2.0, 3.0]
        w[i] = -0.5
        with pytest.raises(rotkit.InvalidInput, match=rf"weights\[{i}\] = -0.5 is negative; weights must be "
                                                      "non-negative"):
            R.identity(3).mean(weights=w)
        with pytest.raises(rotkit.InvalidInput, match=rf"weights\[{i}\] = -0.5 is negative"):
            R.align_vectors([[1, 0, 0], [0, 1, 0], [0, 0, 1]], [[1, 0, 0], [0, 1, 0], [0, 0, 1]], weights=w)
        w[i] = np.nan
        with pytest.raises(rotkit.NonFiniteInput, match=rf"weights\[{i}\]"):
            R.identity(3).mean(weights=w)
        with pytest.raises(rotkit.NonFiniteInput, match=rf"weights\[{i}\]"):
            R.align_vectors([[1, 0, 0], [0, 1, 0], [0, 0, 1]], [[1, 0, 0], [0, 1, 0], [0, 0, 1]], weights=w)


def test_mean_of_single_and_degenerate_weights():
    with pytest.raises(TypeError):
        SRotation.identity().mean()
    with pytest.raises(TypeError):
        R.identity().mean()
    # scipy 1.10 returns the identity for all-zero weights; rotkit refuses them (no mean exists)
    with pytest.raises(rotkit.InvalidInput, match="zero"):
        R.from_quat(random_quats(3)).mean(weights=[0, 0, 0])


# ---- MRP ----------------------------------------------------------------------------------
def test_mrp_against_scipy(pair):
    ours, theirs = pair
    assert_same_array(ours.as_mrp(), theirs.as_mrp(), 1e-15)
    assert np.all(np.linalg.norm(ours.as_mrp(), axis=1) <= 1 + 1e-15)  # CONVENTIONS §5
    p = theirs.as_mrp() * np.random.default_rng(3).uniform(0.2, 3, size=(200, 1))  # shadow set too
    a, b = R.from_mrp(p), SRotation.from_mrp(p)
    # the same rotations; rotkit's quaternion is canonical (w >= 0), scipy's is not for ‖p‖ > 1
    assert same_rotation_quat(a.as_quat(), b.as_quat(), 1e-15)
    assert np.all(a.as_quat()[:, 3] >= 0)
    assert R.from_mrp(p[0]).single and R.from_mrp(p[0]).as_mrp().shape == (3,)
    with pytest.raises(ValueError, match=r"shape \(3,\) or \(N, 3\)"):
        R.from_mrp([1, 2])
    with pytest.raises(rotkit.NonFiniteInput):
        R.from_mrp([np.nan, 0, 0])


# ---- align_vectors ------------------------------------------------------------------------
def test_align_vectors_against_scipy():
    rng = np.random.default_rng(5)
    b = rng.normal(size=(10, 3))
    true = SRotation.from_quat(random_quats(1, seed=4)[0])
    a = true.apply(b) + 1e-3 * rng.normal(size=(10, 3))
    w = rng.uniform(0.5, 2, size=10)
    for kw in ({}, {"weights": w}):
        ra, rssd_a = R.align_vectors(a, b, **kw)
        rb, rssd_b = SRotation.align_vectors(a, b, **kw)
        assert ra.single and type(rssd_a) is type(rssd_b)
        assert same_rotation_quat(ra.as_quat(), rb.as_quat(), 1e-14)
        assert abs(rssd_a - rssd_b) < 1e-12
        ra, _, sa = R.align_vectors(a, b, return_sensitivity=True, **kw)
        rb, _, sb = SRotation.align_vectors(a, b, return_sensitivity=True, **kw)
        assert sa.shape == sb.shape == (3, 3)
        np.testing.assert_allclose(sa, sb, rtol=1e-12, atol=1e-14)


@pytest.mark.parametrize("a,b,kw,msg", [
    ([1, 0, 0], [0, 1, 0], {}, r"shape \(N, 3\)"),
    ([[1, 0, 0], [0, 1, 0]], [[0, 1, 0]], {}, "same shapes"),
    ([[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [1, 0, 0]], {"weights": [1, -1]}, "negative"),
    ([[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [1, 0, 0]], {"weights": [1]}, "number of values"),
])
def test_align_vectors_errors(a, b, kw, msg):
    with pytest.raises(ValueError, match=msg):
        SRotation.align_vectors(a, b, **kw)
    with pytest.raises(ValueError, match=msg):
        R.align_vectors(a, b, **kw)


def test_align_vectors_degenerate_is_refused():
    # scipy 1.10 warns and returns one of infinitely many rotations; rotkit refuses (CONVENTIONS §6)
    with pytest.warns(UserWarning):
        SRotation.align_vectors([[1, 0, 0], [2, 0, 0]], [[0, 1, 0], [0, 2, 0]])
    with pytest.raises(rotkit.InvalidInput, match="collinear|do not fix"):
        R.align_vectors([[1, 0, 0], [2, 0, 0]], [[0, 1, 0], [0, 2, 0]])
    with pytest.raises(rotkit.NonFiniteInput):
        R.align_vectors([[1, 0, 0], [np.nan, 1, 0]], [[0, 1, 0], [1, 0, 0]])


# ---- random -------------------------------------------------------------------------------
def test_random_shapes_and_reproducibility():
    assert R.random().single and R.random().as_quat().shape == (4,)
    assert R.random(5).as_quat().shape == (5, 4) and not R.random(1).single
    assert R.random(0).as_quat().shape == (0, 4)
    np.testing.assert_array_equal(R.random(7, 3).as_quat(), R.random(7, 3).as_quat())
    assert not np.array_equal(R.random(7, 3).as_quat(), R.random(7, 4).as_quat())
    g1, g2 = np.random.default_rng(9), np.random.default_rng(9)
    np.testing.assert_array_equal(R.random(4, g1).as_quat(), R.random(4, g2).as_quat())
    assert not np.array_equal(R.random(4, g1).as_quat(), R.random(4, np.random.default_rng(9)).as_quat())
    np.testing.assert_array_equal(R.random(4, np.random.RandomState(1)).as_quat(),
                                  R.random(4, np.random.RandomState(1)).as_quat())
    np.testing.assert_allclose(np.linalg.norm(R.random(100).as_quat(), axis=1), 1, atol=3e-16)
    with pytest.raises(ValueError):
        R.random(-1)


def test_random_is_uniform():
    # Haar measure = uniform on the unit 3-sphere: E[q_k²] = 1/4 for every component; the angle
    # θ has density (1 − cos θ)/π, so E[θ] = π/2 + 2/π. 20000 samples pin them to ~1%.
    q = R.random(20000, 11).as_quat()
    np.testing.assert_allclose(np.mean(q ** 2, axis=0), 0.25, atol=0.006)
    theta = R.random(20000, 12).magnitude()
    assert abs(theta.mean() - (np.pi / 2 + 2 / np.pi)) < 0.02


# ---- RotationSpline -----------------------------------------------------------------------
@pytest.fixture
def converged_scipy_spline(monkeypatch):
    # scipy 1.10 stops its solve for the key rates at 1e-9 after at most 10 iterations; run it to
    # convergence for the comparison (spline.hpp solves to rounding).
    monkeypatch.setattr(SSpline, "MAX_ITER", 200)
    monkeypatch.setattr(SSpline, "TOL", 1e-15)
    return SSpline


def test_rotation_spline_against_scipy(converged_scipy_spline):
    q = random_quats(6, seed=13)
    times = [0, 1, 2.5, 3, 4, 6]
    a, b = rotkit.RotationSpline(times, R.from_quat(q)), converged_scipy_spline(times, SRotation.from_quat(q))
    t = np.linspace(-0.5, 6.5, 29)
    assert same_rotation_quat(a(t).as_quat(), b(t).as_quat(), 2e-14)
    np.testing.assert_allclose(a(t, 1), b(t, 1), atol=5e-14)
    np.testing.assert_allclose(a(t, 2), b(t, 2), atol=5e-13)
    for order in (1, 2):
        assert a(2.0, order).shape == b(2.0, order).shape == (3,)
        assert a([2.0], order).shape == b([2.0], order).shape == (1, 3)
    assert a(2.0).single and not a([2.0]).single
    # keys are reproduced
    assert same_rotation_quat(a(times).as_quat(), R.from_quat(q).as_quat(), 1e-15)
    s2 = pickle.loads(pickle.dumps(a))
    np.testing.assert_array_equal(s2(t, 1), a(t, 1))


def test_rotation_spline_errors():
    r3 = R.from_quat(random_quats(3))
    s3 = SRotation.from_quat(random_quats(3))
    cases = [(lambda S, r: S([0, 1, 1], r), "strictly increasing"),
             (lambda S, r: S([0, 1], r), "number of rotations"),
             (lambda S, r: S([0], r[:1]), "at least 2 rotations"),
             (lambda S, r: S([0, 1, 2], r)(1.0, 3), "`order` must be 0, 1 or 2")]
    for f, msg in cases:
        with pytest.raises(ValueError, match=msg):
            f(SSpline, s3)
        with pytest.raises(ValueError, match=msg):
            f(rotkit.RotationSpline, r3)
    with pytest.raises(ValueError):
        rotkit.RotationSpline([0], r3[0])
