"""rotkit.identify (python/rotkit/_identify.py on rotkit/identify.hpp): which convention produced
a program's values, recovered from data that other libraries on this machine wrote through
their own APIs (scipy's as_euler in both cases, radians and degrees; transforms3d's 24 axes
strings), the result's convert(), the readings of CONVENTIONS §5b (JPL, inverse), bad input, and
that convert_args fix the data when given to `rotkit batch` and `rotkit convert`."""
import json
import os
import subprocess

import numpy as np
import pytest
from conftest import SEQUENCES

import rotkit
from scipy.spatial.transform import Rotation as SRotation


def known_rotations(n=12, seed=3):
    return SRotation.random(n, random_state=seed)


def class_members(res):
    return [res.candidates[i] for i in res.classes[0].members]


def assert_reads_as(res, unknown, expected_matrices, tol=1e-9):
    R = res.convert(unknown).as_matrix()
    np.testing.assert_allclose(R, expected_matrices, rtol=0, atol=tol)


@pytest.mark.parametrize("seq", SEQUENCES)
@pytest.mark.parametrize("degrees", [False, True])
def test_scipy_as_euler_is_recovered(seq, degrees):
    r = known_rotations()
    angles = r.as_euler(seq, degrees=degrees)
    res = rotkit.identify(rotkit.Rotation.from_quat(r.as_quat()), angles, "euler")
    assert res.fits and res.pairs == 12
    # scipy writes the angles in the order the sequence is written, for R_AB: that hypothesis is in
    # the winning class (with the names no data could tell from it).
    unit = "deg" if degrees else "rad"
    assert any(c.format == "euler-" + seq and c.unit == unit and c.angle_storage == "written"
               and c.direction == "forward" for c in class_members(res)), [c.words for c in class_members(res)]
    assert all(c.consistent for c in class_members(res))
    assert res.best.class_id == 0
    assert_reads_as(res, angles, r.as_matrix())


def test_transforms3d_axes_strings_are_recovered():
    t3d = pytest.importorskip("transforms3d")
    from transforms3d.euler import _AXES2TUPLE, euler2mat, mat2euler
    mats = known_rotations(8, seed=4).as_matrix()
    for axes in _AXES2TUPLE:
        angles = np.array([mat2euler(M, axes) for M in mats])
        # transforms3d's own reading of its angles is the known rotation
        np.testing.assert_allclose([euler2mat(*a, axes) for a in angles], mats, atol=1e-12)
        res = rotkit.identify(mats.reshape(-1, 9), angles, "euler", known_format="matrix")
        assert res.fits, (axes, res.summary)
        # 's' (static) = extrinsic, 'r' (rotating) = intrinsic, angles in the order the letters are written.
        letters = axes[1:]
        expected = "euler-" + (letters if axes[0] == "s" else letters.upper())
        assert any(c.format == expected and c.unit == "rad" and c.angle_storage == "written"
                   and c.direction == "forward" for c in class_members(res)), (axes, res.classes[0].words)
        assert_reads_as(res, angles, mats)
    assert t3d is not None


def test_engine_angles_by_axis_in_degrees():
    # three.js Euler(x, y, z, 'YXZ'): the angles about x, y and z, whatever the order
    r = known_rotations(30, seed=5)
    written = r.as_euler("YXZ", degrees=True)
    by_axis = written[:, [1, 0, 2]]  # Y X Z -> about x, y, z
    res = rotkit.identify(rotkit.Rotation.from_quat(r.as_quat()), by_axis, "euler")
    assert res.fits and not res.ambiguous
    assert "--angles-by-axis" in res.convert_args and "--deg" in res.convert_args
    assert_reads_as(res, by_axis, r.as_matrix())
    assert_reads_as(res, by_axis[0], r.as_matrix()[0])  # one row: one rotation


def test_jpl_quaternions_and_their_equivalent_name():
    r = known_rotations(10, seed=6)
    jpl = r.inv().as_quat()  # JPL numbers of R = Hamilton quaternion of R_BA (CONVENTIONS §5b)
    res = rotkit.identify(r.as_matrix().reshape(-1, 9), jpl, "quat", known_format="matrix")
    assert res.fits
    members = class_members(res)
    assert any(c.product == "jpl" and c.direction == "forward" and c.quat_order == "xyzw" for c in members)
    assert any(c.product == "hamilton" and c.direction == "inverse" and c.quat_order == "xyzw" for c in members)
    assert_reads_as(res, jpl, r.as_matrix())


def test_known_as_array_in_degrees():
    r = known_rotations(6, seed=7)
    res = rotkit.identify(r.as_euler("ZYX", degrees=True), r.as_rotvec(), "rotvec", known_format="euler-ZYX",
                          degrees=True)
    assert res.fits and res.best.unit == "rad" and res.best.direction == "forward"
    assert_reads_as(res, r.as_rotvec(), r.as_matrix())


def test_nothing_fits_and_bad_input():
    r = known_rotations(5, seed=8)
    garbage = np.random.default_rng(1).uniform(-3, 3, size=(5, 3))
    res = rotkit.identify(rotkit.Rotation.from_quat(r.as_quat()), garbage, "euler")
    assert not res.fits and not res.best.consistent
    assert res.summary.startswith("no convention of euler fits; the closest is")
    with pytest.raises(rotkit.InvalidInput, match="no convention of euler fits"):
        res.convert(garbage)
    q = rotkit.Rotation.from_quat(r.as_quat())
    with pytest.raises(rotkit.InvalidInput, match="as many unknown rows"):
        rotkit.identify(q, garbage[:3], "euler")
    with pytest.raises(rotkit.InvalidInput, match="family must be one of euler"):
        rotkit.identify(q, garbage, "eulerish")
    with pytest.raises(rotkit.InvalidInput, match="known_format"):
        rotkit.identify(r.as_quat(), garbage, "euler")
    with pytest.raises(rotkit.InvalidInput, match="quaternion is zero"):
        rotkit.identify(np.zeros((5, 4)), garbage, "euler", known_format="quat-xyzw")
    with pytest.raises(rotkit.InvalidInput, match="finite"):
        rotkit.identify(q, garbage, "euler", tolerance=float("inf"))


def test_the_result_is_read_only_and_the_same_as_the_cli():
    r = known_rotations(4, seed=9)
    angles = r.as_euler("xyz", degrees=True)
    res = rotkit.identify(rotkit.Rotation.from_quat(r.as_quat()), angles, "euler")
    with pytest.raises(Exception):
        res.fits = False
    cli = _cli()
    if cli is None:
        pytest.skip("the rotkit executable is not in this build tree")
    rows = np.hstack([r.as_quat(), angles])
    text = "qx,qy,qz,qw,a,b,c\n" + "".join(",".join(repr(float(v)) for v in row) + "\n" for row in rows)
    out = subprocess.run([cli, "identify", "--json", "--known", "quat-xyzw", "--unknown", "euler"], input=text,
                         capture_output=True, env=_CLI_ENV, text=True, check=True).stdout
    j = json.loads(out)
    assert j["candidates"][0]["convert_args"] == list(res.convert_args)
    assert j["candidates"][0]["words"] == res.best.words
    assert j["tolerance"] == res.tolerance


# The CLI gets the environment without LD_PRELOAD: under the sanitizer build the Python process
# preloads the shared ASan runtime, and the CLI, linked with its own, refuses to start beside it.
_CLI_ENV = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}


def _cli():
    # PYTHONPATH=<build>/python: the executable is <build>/tools/rotkit
    path = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(rotkit.__file__)))),
                        "tools", "rotkit")
    return path if os.path.isfile(path) and os.access(path, os.X_OK) else None


@pytest.mark.parametrize("seq,storage", [("YXZ", "by_axis"), ("zxz", "written"), ("ZYX", "written")])
def test_convert_args_fix_the_data_in_batch_and_convert(tmp_path, seq, storage):
    cli = _cli()
    if cli is None:
        pytest.skip("the rotkit executable is not in this build tree")
    r = known_rotations(25, seed=10)
    written = r.inv().as_euler(seq, degrees=True)  # a passive engine's angles, in degrees
    if storage == "by_axis":
        written = written[:, np.argsort([("xyz".index(c.lower())) for c in seq])]
    res = rotkit.identify(rotkit.Rotation.from_quat(r.as_quat()), written, "euler")
    assert res.fits and "--inverse" in res.convert_args
    assert ("--angles-by-axis" in res.convert_args) == (storage == "by_axis")
    f = tmp_path / "log.csv"
    f.write_text("a,b,c\n" + "".join(",".join(repr(float(v)) for v in row) + "\n" for row in written))
    out = subprocess.run([cli, "batch", *res.convert_args, "--to", "quat-xyzw", str(f)], capture_output=True,
                         env=_CLI_ENV, text=True, check=True).stdout
    q = np.array([[float(v) for v in line.split(",")] for line in out.split("\n")[1:-1]])
    np.testing.assert_allclose(rotkit.Rotation.from_quat(q).as_matrix(), r.as_matrix(), rtol=0, atol=1e-12)
    one = subprocess.run([cli, "convert", *res.convert_args, "--to", "matrix", "--json", "--",
                          *[repr(float(v)) for v in written[0]]], capture_output=True, env=_CLI_ENV, text=True,
                         check=True).stdout
    np.testing.assert_allclose(np.reshape(json.loads(one)["matrix"], (3, 3)), r.as_matrix()[0], rtol=0, atol=1e-12)
    # and the naive reading (the format alone) is wrong, so this test can fail
    naive = subprocess.run([cli, "batch", "--from", "euler-" + seq, "--deg", "--to", "quat-xyzw", str(f)],
                           capture_output=True, env=_CLI_ENV, text=True, check=True).stdout
    qn = np.array([[float(v) for v in line.split(",")] for line in naive.split("\n")[1:-1]])
    assert np.abs(rotkit.Rotation.from_quat(qn).as_matrix() - r.as_matrix()).max() > 0.1


def test_native_element_message_takes_the_jpl_formats():
    code, name, message = rotkit._rotkit.element_message("quat-xyzw-jpl", np.array([0.0, 0, 0, 2]), False)
    assert name == "non_unit_quaternion" and "normalize=True" in message
    assert rotkit._rotkit.element_message("quat-wxyz-jpl", np.array([1.0, 0, 0, 0]), False)[1] == "ok"
