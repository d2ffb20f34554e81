"""Shared inputs of the Python tests: rotkit (the module under test, from PYTHONPATH) beside
scipy 1.10 (the reference), on the same inputs."""
import warnings

import numpy as np
import pytest

import rotkit
from scipy.spatial.transform import Rotation as SRotation
from scipy.spatial.transform import Slerp as SSlerp

assert rotkit.Rotation is not SRotation

SEQUENCES = ["XYZ", "YZX", "ZXY", "XZY", "ZYX", "YXZ", "ZXZ", "XYX", "YZY", "ZYZ", "XZX", "YXY",
             "xyz", "yzx", "zxy", "xzy", "zyx", "yxz", "zxz", "xyx", "yzy", "zyz", "xzx", "yxy"]


def random_quats(n, seed=0):
    """n quaternions (x, y, z, w), not normalized (norms 0.5 to 2), w of both signs."""
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    return q * rng.uniform(0.5, 2.0, size=(n, 1))


def same_rotation_quat(a, b, tol=1e-14):
    """True when the quaternions (..., 4) are equal up to sign, element by element."""
    a, b = np.asarray(a), np.asarray(b)
    d = np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))
    return bool(np.all(d <= tol))


def assert_same_array(ours, theirs, tol=1e-14):
    """Same type, shape and dtype, values within tol."""
    assert type(ours) is type(theirs), (type(ours), type(theirs))
    if isinstance(ours, np.ndarray):
        assert ours.shape == theirs.shape, (ours.shape, theirs.shape)
        assert ours.dtype == theirs.dtype, (ours.dtype, theirs.dtype)
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=tol)


def no_warnings(f, *args, **kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        return f(*args, **kwargs)


@pytest.fixture
def quats():
    return random_quats(200)


@pytest.fixture
def pair(quats):
    """The same rotations in rotkit and in scipy."""
    return rotkit.Rotation.from_quat(quats), SRotation.from_quat(quats)
