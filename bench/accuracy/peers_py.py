#!/usr/bin/python3
"""Python peers of the rotkit accuracy report: scipy.spatial.transform and transforms3d.

Called by rotkit_accuracy as `/usr/bin/python3 peers_py.py DIR`. DIR holds manifest.txt (one
line per family: id op n in_cols out_cols), <id>.in (n x in_cols float64, the report's input
layout), <id>.conv (the Euler convention of each sample). For every library that imports,
this writes <id>.<lib>.out (n x out_cols float64; NaN rows where the library raised) for the
operations it has, then the library names to libs.txt. The errors are computed by the C++
side, in quad, exactly as for rotkit. A missing library is skipped with a note.

Layouts: quaternion (w, x, y, z); matrix row-major; rotation vector; axis-angle (n, angle);
Euler angles in the order the convention is written; slerp (q0, q1, t).
"""
import os
import sys

import numpy as np

DIR = sys.argv[1]
T3D_CAP = 5000  # transforms3d works one sample at a time in Python: fewer samples


def load():
    fams = []
    with open(os.path.join(DIR, "manifest.txt")) as m:
        for line in m:
            fid, op, n, k, ko = line.split()
            n, k, ko = int(n), int(k), int(ko)
            x = np.fromfile(os.path.join(DIR, fid + ".in"), dtype=np.float64).reshape(n, k)
            with open(os.path.join(DIR, fid + ".conv")) as c:
                conv = [s.strip() for s in c]
            fams.append((fid, op, x, conv, ko))
    return fams


def wxyz_to_xyzw(q):
    return q[:, [1, 2, 3, 0]]


def xyzw_to_wxyz(q):
    return q[:, [3, 0, 1, 2]]


# ------------------------------------------------------------------------------------ scipy
def scipy_eval(op, x, conv):
    from scipy.spatial.transform import Rotation as R, Slerp

    n = x.shape[0]
    if op == "q2m":
        return R.from_quat(wxyz_to_xyzw(x)).as_matrix().reshape(n, 9)
    if op == "m2q":
        return xyzw_to_wxyz(R.from_matrix(x.reshape(n, 3, 3)).as_quat())
    if op == "q2m2q":
        return xyzw_to_wxyz(R.from_matrix(R.from_quat(wxyz_to_xyzw(x)).as_matrix()).as_quat())
    if op == "rv2q":
        return xyzw_to_wxyz(R.from_rotvec(x).as_quat())
    if op == "rv2m":
        return R.from_rotvec(x).as_matrix().reshape(n, 9)
    if op == "q2rv":
        return R.from_quat(wxyz_to_xyzw(x)).as_rotvec()
    if op == "m2rv":
        return R.from_matrix(x.reshape(n, 3, 3)).as_rotvec()
    if op == "nearest":  # from_matrix orthogonalizes a non-rotation (documented approximation)
        return R.from_matrix(x.reshape(n, 3, 3)).as_matrix().reshape(n, 9)
    if op in ("e2m2e", "q2e", "m2e"):
        # scipy: upper case = intrinsic, lower case = extrinsic, angles as written (as rotkit).
        out = np.full((n, 3), np.nan)
        conv = np.array(conv)
        for seq in sorted(set(conv)):
            idx = np.nonzero(conv == seq)[0]
            if op == "e2m2e":
                r = R.from_matrix(R.from_euler(seq, x[idx]).as_matrix())
            elif op == "q2e":
                r = R.from_quat(wxyz_to_xyzw(x[idx]))
            else:
                r = R.from_matrix(x[idx].reshape(-1, 3, 3))
            out[idx] = r.as_euler(seq)
        return out
    if op == "slerp":
        # One Slerp over the keyframes q0_0, q1_0, q0_1, q1_1, ... at times 0, 1, 2, 3, ...,
        # evaluated at 2i + t (t has 20 fractional bits, so 2i + t is exact).
        keys = np.empty((2 * n, 4))
        keys[0::2] = wxyz_to_xyzw(x[:, 0:4])
        keys[1::2] = wxyz_to_xyzw(x[:, 4:8])
        s = Slerp(np.arange(2 * n, dtype=np.float64), R.from_quat(keys))
        times = 2 * np.arange(n, dtype=np.float64) + x[:, 8]
        return xyzw_to_wxyz(s(times).as_quat())
    return None


# ------------------------------------------------------------------------------ transforms3d
def t3d_axes(conv):
    # transforms3d: 's' = static (extrinsic) axes, 'r' = rotating (intrinsic), angles as written.
    return ("r" if conv.isupper() else "s") + conv.lower()


def t3d_eval(op, x, conv):
    from transforms3d import axangles, euler, quaternions
    from transforms3d import _gohlketransforms as gohlke

    def rv2aa(r):
        th = float(np.linalg.norm(r))
        return (r / th if th > 0 else np.array([1.0, 0, 0])), th

    def one(i):
        v = x[i]
        if op == "q2m":
            return quaternions.quat2mat(v).reshape(9)
        if op == "m2q":
            return quaternions.mat2quat(v.reshape(3, 3))
        if op == "q2m2q":
            return quaternions.mat2quat(quaternions.quat2mat(v))
        if op == "rv2q":
            return quaternions.axangle2quat(*rv2aa(v))
        if op == "rv2m":
            return axangles.axangle2mat(*rv2aa(v)).reshape(9)
        if op == "aa2m":
            return axangles.axangle2mat(v[0:3], v[3]).reshape(9)
        if op == "q2rv":
            a, th = quaternions.quat2axangle(v)
            return np.asarray(a) * th
        if op == "m2rv":
            a, th = axangles.mat2axangle(v.reshape(3, 3))
            return np.asarray(a) * th
        if op == "e2m2e":
            ax = t3d_axes(conv[i])
            return np.array(euler.mat2euler(euler.euler2mat(v[0], v[1], v[2], ax), ax))
        if op == "q2e":
            return np.array(euler.quat2euler(v, t3d_axes(conv[i])))
        if op == "m2e":
            return np.array(euler.mat2euler(v.reshape(3, 3), t3d_axes(conv[i])))
        if op == "slerp":
            return gohlke.quaternion_slerp(v[0:4], v[4:8], v[8])  # (w, x, y, z)
        return None

    if op == "nearest":
        return None
    n = min(x.shape[0], T3D_CAP)
    rows = []
    for i in range(n):
        try:
            r = one(i)
            if r is None:
                return None
            rows.append(np.asarray(r, dtype=np.float64))
        except Exception:  # a failure of the peer on this sample
            rows.append(None)
    width = next((len(r) for r in rows if r is not None), 0)
    return np.array([r if r is not None else np.full(width, np.nan) for r in rows])


def main():
    fams = load()
    libs, notes = [], []
    try:
        import scipy

        libs.append(("scipy", scipy_eval, "scipy " + scipy.__version__))
    except ImportError as e:
        notes.append("scipy not available (%s)." % e)
    try:
        import transforms3d

        libs.append(("transforms3d", t3d_eval, "transforms3d " + transforms3d.__version__))
    except ImportError as e:
        notes.append("transforms3d not available (%s)." % e)
    for name, fn, _ in libs:
        for fid, op, x, conv, ko in fams:
            with np.errstate(all="ignore"):
                try:
                    y = fn(op, x, conv)
                except Exception as e:  # the whole family failed: report as NaN rows
                    notes.append("%s failed on %s (%s): %s." % (name, fid, op, e))
                    y = np.full((x.shape[0], ko), np.nan)
            if y is None:
                continue
            np.ascontiguousarray(y, dtype=np.float64).reshape(-1, ko).tofile(os.path.join(DIR, "%s.%s.out" % (fid, name)))
    with open(os.path.join(DIR, "libs.txt"), "w") as f:
        for name, _, _ in libs:
            f.write(name + "\n")
    with open(os.path.join(DIR, "notes.txt"), "w") as f:
        f.write("Python peers: " + ", ".join(v for _, _, v in libs) + ". " + " ".join(notes) + "\n")


if __name__ == "__main__":
    main()
