#!/usr/bin/env python3
"""Tests of `rotkit draw` and `rotkit plot`: the SVG they write, read back with xml.etree.

Usage: python3 tests/cli/test_draw_cli.py path/to/rotkit

Standard library only. Every number is derived here, independently of rotkit: rotation
matrices from the closed forms of docs/CONVENTIONS.md (§1 axis rotations, §2 Euler sequences,
intrinsic = post-multiplied, extrinsic = pre-multiplied, the gimbal-lock rule, §4 quaternions,
§5 rotation vectors) and the projection documented in `rotkit draw --help` (orthographic,
azimuth 35°, elevation 25°, z up, 150 px per unit, 100 px in the --steps panels). Prints every
failed check and exits non-zero if there was any.
"""

import math
import os
import random
import re
import shutil
import subprocess
import tempfile
import xml.dom.minidom
import xml.etree.ElementTree as ET

from closed_forms import AXIS_R, Rx, Ry, Rz, euler_matrix, matmul, matvec

from harness import ROTKIT_CMD, check, finish, run

NS = "{http://www.w3.org/2000/svg}"
TMP = tempfile.mkdtemp(prefix="rotkit-draw-test-")


def svg_of(*args, stdin=None):
    """Runs a subcommand that prints SVG on stdout; returns the parsed root (or None)."""
    rc, out, err = run(*args, stdin=stdin)
    if not check(rc == 0, f"{args}: exit {rc}, stderr {err.strip()}"):
        return None
    try:
        root = ET.fromstring(out)
    except ET.ParseError as e:
        check(False, f"{args}: the SVG does not parse: {e}")
        return None
    check_self_contained(root, out, str(args))
    return root


def check_self_contained(root, text, what):
    """No scripts, no external references, nothing that loads anything (a picture must be safe to open anywhere)."""
    check(root.tag == NS + "svg", f"{what}: the root is <svg> in the SVG namespace, not {root.tag}")
    for el in root.iter():
        tag = el.tag.replace(NS, "")
        check(tag not in ("script", "foreignObject", "image", "iframe", "a", "style"),
              f"{what}: forbidden element <{tag}>")
        for k, v in el.attrib.items():
            if k.endswith("href"):
                check(v.startswith("#"), f"{what}: an external reference {k}={v!r}")
            check(not k.startswith("on"), f"{what}: an event handler attribute {k}")
            for ref in re.findall(r"url\(([^)]*)\)", v):
                check(ref.startswith("#"), f"{what}: url({ref}) is not a reference into the document")
            if k.endswith("href") or "url(" in v:
                target = (re.findall(r"url\(#([^)]*)\)", v) or [v[1:]])[0]
                check(root.find(f".//*[@id='{target}']") is not None, f"{what}: reference #{target} has no target")
    check("<script" not in text and "javascript:" not in text, f"{what}: script text in the SVG")


def by_id(root, id_):
    return root.find(f".//*[@id='{id_}']")


def texts(el):
    return ["".join(t.itertext()) for t in el.iter(NS + "text")]


def all_text(el):
    return "\n".join(texts(el))


def has_class(el, c):
    return c in el.attrib.get("class", "").split()


# ---- independent math -----------------------------------------------------------------------

D = math.pi / 180


def quat_matrix(w, x, y, z):  # CONVENTIONS §4
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def rotvec_matrix(r):  # CONVENTIONS §5: Rodrigues
    t = math.sqrt(sum(c * c for c in r))
    if t == 0:
        return [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    n = [c / t for c in r]
    K = [[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]]
    K2 = matmul(K, K)
    return [[(i == j) + math.sin(t) * K[i][j] + (1 - math.cos(t)) * K2[i][j] for j in range(3)] for i in range(3)]


def col(R, j):
    return [R[0][j], R[1][j], R[2][j]]


def project(p, origin, scale, az=35.0, el=25.0):
    """The projection of `rotkit draw --help`: X = X0 + s p·r, Y = Y0 − s p·u."""
    a, e = az * D, el * D
    r = [-math.sin(a), math.cos(a), 0]
    u = [-math.sin(e) * math.cos(a), -math.sin(e) * math.sin(a), math.cos(e)]
    return (origin[0] + scale * sum(pi * ri for pi, ri in zip(p, r)),
            origin[1] - scale * sum(pi * ui for pi, ui in zip(p, u)))


def frame_tips(root, group_id):
    """{axis letter: ((x1, y1), (x2, y2))} of the arrows in a frame group."""
    g = by_id(root, group_id)
    if not check(g is not None, f"a group {group_id}"):
        return {}
    out = {}
    for line in g.iter(NS + "line"):
        for a in "xyz":
            if has_class(line, "axis-" + a):
                out[a] = ((float(line.get("x1")), float(line.get("y1"))), (float(line.get("x2")), float(line.get("y2"))))
                check(line.get("marker-end", "").startswith("url(#"), f"{group_id} {a}: an arrowhead marker")
    check(sorted(out) == ["x", "y", "z"], f"{group_id}: three axis arrows, got {sorted(out)}")
    return out


def check_frame(root, group_id, R, scale, what, az=35.0, el=25.0):
    tips = frame_tips(root, group_id)
    for j, a in enumerate("xyz"):
        if a not in tips:
            continue
        origin, tip = tips[a]
        want = project(col(R, j), origin, scale, az, el)
        check(math.dist(tip, want) < 2e-3, f"{what}: {group_id} {a} tip {tip} != projected column {j} {want}")


def check_colours(root, group_id, what):
    g = by_id(root, group_id)
    if g is None:
        return
    colours = {"x": "#d62728", "y": "#2ca02c", "z": "#1f77b4"}
    for line in g.iter(NS + "line"):
        for a, c in colours.items():
            if has_class(line, "axis-" + a):
                check(line.get("stroke") == c, f"{what}: {group_id} axis {a} stroke {line.get('stroke')} != {c}")


# ---- rotkit draw: one rotation ----------------------------------------------------------------

cases = [
    (["--from", "euler-ZYX", "--deg", "30", "45", "60"], euler_matrix("ZYX", [30 * D, 45 * D, 60 * D])),
    (["--from", "euler-zxz", "--", "0.3", "-1.1", "2.5"], euler_matrix("zxz", [0.3, -1.1, 2.5])),
    (["--from", "quat-wxyz", "0.9238795325112867", "0", "0", "0.3826834323650898"],
     quat_matrix(0.9238795325112867, 0, 0, 0.3826834323650898)),
    (["--from", "quat-xyzw", "--", "0.5", "-0.5", "0.5", "0.5"], quat_matrix(0.5, 0.5, -0.5, 0.5)),
    (["--from", "rotvec", "--", "0.4", "-0.9", "1.3"], rotvec_matrix([0.4, -0.9, 1.3])),
    (["--from", "rpy", "--deg", "10", "20", "30"], matmul(matmul(Rz(30 * D), Ry(20 * D)), Rx(10 * D))),
    (["--from", "matrix", "0", "-1", "0", "1", "0", "0", "0", "0", "1"], Rz(90 * D)),
]
for args, R in cases:
    root = svg_of("draw", *args)
    if root is None:
        continue
    what = "draw " + " ".join(args)
    check_frame(root, "frame-A", [[1, 0, 0], [0, 1, 0], [0, 0, 1]], 150, what)
    check_frame(root, "frame-B", R, 150, what)
    check_colours(root, "frame-B", what)
    # The faded reference frame is faded, the rotated one is not.
    for line in by_id(root, "frame-A").iter(NS + "line"):
        check(float(line.get("opacity", "1")) < 0.6, f"{what}: frame A is faded")
    for line in by_id(root, "frame-B").iter(NS + "line"):
        check(float(line.get("opacity", "1")) == 1, f"{what}: frame B is solid")
    # Labels x_A ... z_B.
    labels = [t for t in texts(by_id(root, "axis-labels"))]
    check(sorted(labels) == sorted(["xA", "yA", "zA", "xB", "yB", "zB"]), f"{what}: axis labels {labels}")
    # The matrix underneath, rounded to 4 decimals, and the input as given.
    for i in range(3):
        for j in range(3):
            el = by_id(root, f"r{i + 1}{j + 1}")
            want = f"{R[i][j]:.4f}"
            if want == "-0.0000":
                want = "0.0000"
            check(el is not None and el.text == want, f"{what}: matrix entry r{i + 1}{j + 1} "
                  f"{None if el is None else el.text} != {want}")
    inp = by_id(root, "input")
    shown = "".join(inp.itertext()) if inp is not None else ""
    fmt = args[args.index("--from") + 1]
    check(fmt in shown, f"{what}: the input format {fmt} is written underneath: {shown!r}")
    nums = [a for a in args[2:] if a not in ("--", "--deg")]
    check("(" + ", ".join(n if n != "-0" else "0" for n in nums) + ")" in shown.replace(" -", " -"),
          f"{what}: the input values are written underneath: {shown!r}")

# ---- rotkit draw --steps ------------------------------------------------------------------------


def step_frames(seq, angles):
    """Frames after each step (CONVENTIONS §2): intrinsic F_k = F_{k-1} R_a(θ_k), extrinsic
    F_k = R_a(θ_k) F_{k-1}."""
    F = [[[1, 0, 0], [0, 1, 0], [0, 0, 1]]]
    for ch, t in zip(seq, angles):
        Rk = AXIS_R[ch.lower()](t)
        F.append(matmul(F[-1], Rk) if seq.isupper() else matmul(Rk, F[-1]))
    return F


def view_of(root):
    m = re.search(r"azimuth (-?\d+)°, elevation (-?\d+)°", all_text(root))
    check(m is not None, "the --steps picture states its view")
    return (float(m.group(1)), float(m.group(2))) if m else (35.0, 25.0)


def check_steps(args, seq, angles, what):
    root = svg_of("draw", *args)
    if root is None:
        return None
    panels = [g for g in root.iter(NS + "g") if has_class(g, "panel")]
    check(len(panels) == 3, f"{what}: 3 panels, got {len(panels)}")
    az, el = view_of(root)
    F = step_frames(seq, angles)
    for k in range(3):
        panel = by_id(root, f"step-{k + 1}")
        if not check(panel is not None, f"{what}: panel step-{k + 1}"):
            continue
        # The frames before (faded) and after (solid), as projected columns.
        check_frame(panel, f"frame-{k}", F[k], 100, f"{what} step {k + 1}", az, el)
        check_frame(panel, f"frame-{k + 1}", F[k + 1], 100, f"{what} step {k + 1}", az, el)
        # The axis turned about: the moving axis F_{k-1} e_a (intrinsic), the fixed e_a (extrinsic).
        letter = seq[k].lower()
        a = "xyz".index(letter)
        axis = col(F[k], a) if seq.isupper() else [float(i == a) for i in range(3)]
        line = [l for l in panel.iter(NS + "line") if has_class(l, "rotation-axis")]
        if check(len(line) == 1, f"{what} step {k + 1}: one rotation-axis line"):
            l = line[0]
            origin = frame_tips(panel, f"frame-{k}")["x"][0]
            p0, p1 = (float(l.get("x1")), float(l.get("y1"))), (float(l.get("x2")), float(l.get("y2")))
            w0 = project([-1.3 * c for c in axis], origin, 100, az, el)
            w1 = project([1.3 * c for c in axis], origin, 100, az, el)
            check(math.dist(p0, w0) < 2e-3 and math.dist(p1, w1) < 2e-3,
                  f"{what} step {k + 1}: the rotation axis {p0}-{p1} is not the projected axis {w0}-{w1}")
            check(l.get("stroke-dasharray") is not None, f"{what} step {k + 1}: the rotation axis is dashed")
        label = "".join(panel.find(f".//*[@class='rotation-axis-label']").itertext())
        check(label == ("moving " + letter + "′" * k if seq.isupper() else "fixed " + letter),
              f"{what} step {k + 1}: axis label {label!r}")
        # The angle as an arc (none for a zero angle): intrinsic from 0.7 F_{k-1} e_u to 0.7 F_k e_u.
        arcs = [p for p in panel.iter(NS + "polyline") if has_class(p, "angle-arc")]
        if abs(angles[k]) < 1e-12:
            check(len(arcs) == 0, f"{what} step {k + 1}: no arc for a zero angle")
        elif check(len(arcs) == 1, f"{what} step {k + 1}: one angle arc"):
            pts = [tuple(map(float, p.split(","))) for p in arcs[0].get("points").split()]
            check(arcs[0].get("marker-end", "").startswith("url(#"), f"{what} step {k + 1}: the arc has an arrowhead")
            if seq.isupper():
                u = min(j for j in range(3) if j != a)
                origin = frame_tips(panel, f"frame-{k}")["x"][0]
                s0 = project([0.7 * c for c in col(F[k], u)], origin, 100, az, el)
                s1 = project([0.7 * c for c in col(F[k + 1], u)], origin, 100, az, el)
                check(math.dist(pts[0], s0) < 2e-3 and math.dist(pts[-1], s1) < 2e-3,
                      f"{what} step {k + 1}: the arc runs {pts[0]} -> {pts[-1]}, not {s0} -> {s1}")
            else:
                # Extrinsic: in the plane through the origin perpendicular to the fixed axis, from
                # the in-plane part of the moving axis farthest from it, turned by the angle.
                best, w = -1, None
                for j in range(3):
                    v = col(F[k], j)
                    d = sum(vi * ai for vi, ai in zip(v, axis))
                    perp = [vi - d * ai for vi, ai in zip(v, axis)]
                    norm = math.sqrt(sum(c * c for c in perp))
                    if j != a and norm > best + 1e-9:
                        best, w = norm, [c / norm for c in perp]
                origin = frame_tips(panel, f"frame-{k}")["x"][0]
                s0 = project([0.7 * c for c in w], origin, 100, az, el)
                s1 = project([0.7 * c for c in matvec(AXIS_R[letter](angles[k]), w)], origin, 100, az, el)
                check(math.dist(pts[0], s0) < 2e-3 and math.dist(pts[-1], s1) < 2e-3,
                      f"{what} step {k + 1}: the extrinsic arc runs {pts[0]} -> {pts[-1]}, not {s0} -> {s1}")
        title = "".join(panel.find(f".//*[@class='step-title']").itertext())
        check(f"R{letter}(" in title, f"{what} step {k + 1}: title {title!r} names R{letter}")
    return root


def deg_text(x):
    s = f"{x:.4f}".rstrip("0").rstrip(".")
    return "0" if s == "-0" else s


intrinsic = check_steps(["--from", "euler-ZYX", "--deg", "--steps", "euler-ZYX", "30", "45", "60"], "ZYX",
                        [30 * D, 45 * D, 60 * D], "steps ZYX")
if intrinsic is not None:
    t = all_text(intrinsic)
    check("α = 30°" in t and "β = 45°" in t and "γ = 60°" in t, "steps ZYX: the three angles are written")
    check(by_id(intrinsic, "gimbal-lock") is None and "Gimbal lock" not in t, "steps ZYX: no gimbal-lock note")
    check("R = Rz(α) Ry(β) Rx(γ)" in t, "steps ZYX: the product is written intrinsic-style")
    check_frame(by_id(intrinsic, "step-3"), "frame-3", euler_matrix("ZYX", [30 * D, 45 * D, 60 * D]), 100,
                "steps ZYX: frame 3 is R", *view_of(intrinsic))

# Extrinsic xyz of the same rotation: Rz(60°) Ry(45°) Rx(30°) = intrinsic ZYX (60, 45, 30) (§2).
R = euler_matrix("ZYX", [60 * D, 45 * D, 30 * D])
ext = check_steps(["--from", "matrix", "--steps", "xyz", "--deg", *[repr(v) for row in R for v in row]], "xyz",
                  [30 * D, 45 * D, 60 * D], "steps xyz")
if ext is not None:
    t = all_text(ext)
    check("R = Rz(γ) Ry(β) Rx(α)" in t, "steps xyz: the product is written extrinsic-style")
    check("fixed" in t and "extrinsic" in t, "steps xyz: says the axes are fixed")

# Proper Euler, radians.
check_steps(["--from", "euler-ZXZ", "--steps", "euler-ZXZ", "0.4", "1.2", "-0.7"], "ZXZ", [0.4, 1.2, -0.7],
            "steps ZXZ rad")

# Gimbal lock (§2): rpy (roll 10°, pitch 90°, yaw 20°) = ZYX (20°, 90°, 10°); at θ = +90° the
# default policy sets ψ = 0 and φ = atan2(r12, r22); zero-third sets φ = 0 and ψ absorbs.
R = matmul(matmul(Rz(20 * D), Ry(90 * D)), Rx(10 * D))
phi = math.atan2(R[0][1], R[1][1])
for policy, zeroed, angles in (("zero-first", 0, [0.0, 90 * D, phi]), ("zero-third", 2, None)):
    args = ["--from", "rpy", "--deg", "--steps", "ZYX", "--gimbal-policy", policy, "10", "90", "20"]
    if angles is None:
        # ψ absorbs: Rz(ψ) Ry(90°) = R  =>  ψ = atan2(-r12, r22) at θ = +90° (R e_y = (−sin ψ, cos ψ, 0)).
        angles = [math.atan2(-R[0][1], R[1][1]), 90 * D, 0.0]
    root = check_steps(args, "ZYX", angles, "lock " + policy)
    if root is None:
        continue
    note = by_id(root, "gimbal-lock")
    if check(note is not None, f"lock {policy}: a gimbal-lock note"):
        nt = all_text(note)
        greek = "αβγ"[zeroed]
        which = "first" if zeroed == 0 else "third"
        check("Gimbal lock" in nt and "β = 90°" in nt, f"lock {policy}: the note says gimbal lock at β = 90°: {nt!r}")
        check(f"{policy} set the {which} angle {greek} = 0" in nt, f"lock {policy}: the note names {greek}: {nt!r}")
    panel_note = by_id(root, f"step-{zeroed + 1}").find(".//*[@class='lock-policy-note']")
    check(panel_note is not None, f"lock {policy}: panel {zeroed + 1} says its angle was set by the policy")
    t = all_text(root)
    want = [deg_text(a / D) for a in angles]
    check(f"α = {want[0]}°,  β = {want[1]}°,  γ = {want[2]}°" in t,
          f"lock {policy}: decomposition {want} written (independent, §2)")

# ---- PNG output --------------------------------------------------------------------------------

# rsvg-convert is optional (scripts/install-deps.sh --png): without it the PNG checks are
# skipped, and the missing-converter path below is tested either way.
HAVE_RSVG = shutil.which("rsvg-convert") is not None
if HAVE_RSVG:
    png = os.path.join(TMP, "frame.png")
    rc, out, err = run("draw", "--from", "euler-ZYX", "--deg", "-o", png, "30", "45", "60")
    if check(rc == 0, f"draw -o frame.png: exit {rc} {err}"):
        with open(png, "rb") as f:
            check(f.read(8) == b"\x89PNG\r\n\x1a\n", "draw -o frame.png writes a PNG")
    svg = os.path.join(TMP, "steps.svg")
    rc, out, err = run("draw", "--from", "euler-ZYX", "--deg", "--steps", "ZYX", "-o", svg, "--png", "30", "45", "60")
    check(rc == 0 and os.path.exists(svg) and os.path.exists(os.path.join(TMP, "steps.png")),
          f"draw -o steps.svg --png writes both: exit {rc} {err}")
    check(sorted(os.listdir(TMP)) == ["frame.png", "steps.png", "steps.svg"], f"no temporary files left: {os.listdir(TMP)}")
else:
    print("note: rsvg-convert not found; PNG output checks skipped")
env = dict(os.environ, ROTKIT_SVG_TO_PNG=os.path.join(TMP, "no-such-converter"))
kept = os.path.join(TMP, "kept.svg")
rc, out, err = run("draw", "--from", "rpy", "-o", kept, "--png", "0", "0", "0", env=env)
check(rc == 4 and "librsvg2-bin" in err and os.path.exists(kept) and not os.path.exists(os.path.join(TMP, "kept.png")),
      f"a missing PNG converter: exit 4, says what to install, keeps the SVG: exit {rc} {err}")
rc, out, err = run("draw", "--from", "rpy", "-o", os.path.join(TMP, "only.png"), "0", "0", "0", env=env)
check(rc == 4 and not [f for f in os.listdir(TMP) if f.startswith("only")], f"-o only.png without converter: no file left")

# ---- usage and input errors ----------------------------------------------------------------------

for args, code, what in [
    (["draw", "--from", "eular-ZYX", "1", "2", "3"], 2, "unknown format"),
    (["draw", "--from", "euler-ZYX", "1", "2"], 2, "too few values"),
    (["draw", "--from", "euler-ZYX", "1", "2", "x"], 2, "not a number"),
    (["draw", "--from", "euler-ZYX", "--steps", "matrix", "1", "2", "3"], 2, "--steps not Euler"),
    (["draw", "--from", "euler-ZYX", "--steps", "euler-ZZX", "1", "2", "3"], 2, "--steps bad sequence"),
    (["draw", "--from", "euler-ZYX", "--png", "1", "2", "3"], 2, "--png without -o"),
    (["draw", "--from", "euler-ZYX", "--gimbal-policy", "zero-second", "1", "2", "3"], 2, "bad policy"),
    (["draw", "--from", "euler-ZYX", "--bogus", "1", "2", "3"], 2, "unknown flag"),
    (["draw", "--from", "quat-wxyz", "1", "1", "0", "0"], 3, "non-unit quaternion"),
    (["draw", "--from", "rpy", "-o", TMP, "0", "0", "0"], 2, "-o names a directory"),
    (["draw", "--from", "rpy", "-o", os.path.join(TMP, "no-such-dir", "x.svg"), "0", "0", "0"], 4, "-o unwritable"),
    (["draw", "--from", "matrix", "1", "0", "0", "0", "1", "0", "0", "0", "-1"], 3, "reflection"),
    (["plot", "--from", "quat-wxyz", "--to", "euler-ZYX,rotvec", "-"], 2, "two --to formats"),
    (["plot", "--from", "quat-wxyz", "--to", "rotvec", os.path.join(TMP, "missing.csv")], 2, "missing input"),
    (["plot", "--from", "quat-wxyz", "--to", "rotvec", "--png", "-"], 2, "plot --png without -o"),
]:
    rc, out, err = run(*args, stdin="")
    check(rc == code and err.startswith("rotkit: error:") and out == "",
          f"{what}: exit {rc} (want {code}), stderr {err.strip()!r}, stdout {out[:60]!r}")
rc, out, err = run("draw", "--from", "quat-wxyz", "1", "1", "0", "0")
check("--normalize" in err, "draw names the repair, as convert does")

# --steps takes SEQ or euler-SEQ: a refusal quotes the argument as typed (never a name with
# "euler-" put in front of it) and says that --steps takes an Euler sequence.
for typed in ("rotvec", "matrix", "quat-wxyz", "rpy", "gibbs", "euler-rotvec", "ZZX", "euler-ZZX", "zyx1", "XYZW",
              "euler-", "", "all", "ZyX"):
    rc, out, err = run("draw", "--from", "euler-ZYX", "--steps", typed, "1", "2", "3")
    check(rc == 2 and f"--steps: '{typed}' is " in err and "Euler sequence" in err and "SEQ or euler-SEQ" in err and
          f"'euler-{typed}'" not in err and out == "",
          f"--steps {typed!r}: exit 2 quoting the argument as given, naming what --steps takes: {rc} {err.strip()!r}")
rc, out, err = run("draw", "--from", "euler-ZYX", "--steps", "rpy", "1", "2", "3")
check("--steps ZYX" in err, f"--steps rpy: points to the sequence rpy's angles are: {err.strip()!r}")
for typed in ("ZYX", "euler-ZYX", "zxz", "euler-xyz"):
    rc, out, err = run("draw", "--from", "euler-ZYX", "--steps", typed, "1", "2", "3")
    check(rc == 0 and "<svg" in out, f"--steps {typed}: accepted: {rc} {err.strip()}")

for sub in ("draw", "plot"):
    rc, out, err = run(sub, "--help")
    check(rc == 0 and "Examples:" in out and f"rotkit {sub} --from" in out, f"{sub} --help has examples")
rc, out, err = run("draw", "--help")
check("azimuth 35°" in out and "elevation 25°" in out, "draw --help documents the projection")

# ---- rotkit plot ----------------------------------------------------------------------------------

# Every string in the SVG is valid UTF-8 XML text, whatever the bytes given: bytes that are not
# UTF-8 become U+FFFD (one per maximal subpart, as Python's decoder does), and so do the
# characters XML 1.0 forbids (C0 controls other than tab, LF, CR; U+FFFE, U+FFFF).


def xml_text(b):
    s = b.decode("utf-8", "replace")
    return "".join("\ufffd" if (ord(c) < 0x20 and c not in "\t\n\r") or c in "\ufffe\uffff" else c for c in s)


def picture_bytes(args, stdin=b""):
    p = subprocess.run([*ROTKIT_CMD, *args], input=stdin, capture_output=True, timeout=60)
    return p.returncode, p.stdout, p.stderr.decode(errors="replace")


def parse_both(svg, what):
    """The document parsed by two XML parsers (expat through ElementTree, and minidom)."""
    try:
        root = ET.fromstring(svg)
        xml.dom.minidom.parseString(svg)
        return root
    except Exception as e:  # noqa: BLE001 - any parser error is the failure being tested
        check(False, f"{what}: the SVG is not well-formed XML: {e}")
        return None


Q_CSV = b"qw,qx,qy,qz\n1,0,0,0\n0.8,0.6,0,0\n"
title_cases = [b"caf\xe9 au lait", b"\xff\xfe", b"cut \xe2\x82", b"cut \xe2\x82A", b"overlong \xc0\xaf \xe0\x80\xaf",
               b"surrogate \xed\xa0\x80", b"beyond \xf4\x90\x80\x80 \xf5\xf8", b"controls \x01\x07\x1b\x7f\x0b\x0c",
               b"nonchars \xef\xbf\xbe \xef\xbf\xbf", "valid °αβ😀 \t&<>\"'".encode(), b"\x80\x80\xbf", b"\xc3"]
rng = random.Random(20261222)
title_cases += [bytes(rng.randrange(1, 256) for _ in range(rng.randrange(1, 24))) for _ in range(150)]
for t in title_cases:
    rc, out, err = picture_bytes(["plot", "--from", "quat-wxyz", "--to", "rotvec", "--title", t, "-"], Q_CSV)
    root = parse_both(out, f"plot --title {t!r}") if check(rc == 0, f"plot --title {t!r}: exit {rc} {err}") else None
    if root is not None:
        want = xml_text(t)
        check(root.find(NS + "title").text == want and by_id(root, "title") is None and
              any(all_text(el) == want for el in root.iter(NS + "text")),
              f"plot --title {t!r}: <title> and the heading are {want!r}: {root.find(NS + 'title').text!r}")
# the time column's name (the x-axis label) and the input file's name (the default title)
for name in (b"t\xe9", b"\xff", b"a\x01b", b"z\xe2\x82"):
    csv_text = b"qw,qx,qy,qz," + name + b"\n1,0,0,0,0\n0.8,0.6,0,0,1\n"
    rc, out, err = picture_bytes(["plot", "--from", "quat-wxyz", "--to", "rotvec", "--time", "5", "-"], csv_text)
    root = parse_both(out, f"plot, time column {name!r}") if check(rc == 0, f"plot time column {name!r}: {rc} {err}") else None
    if root is not None:
        check(any(all_text(el) == "time: " + xml_text(name) for el in root.iter(NS + "text")),
              f"plot, time column {name!r}: the x label names it as {xml_text(name)!r}")
    f_name = os.path.join(os.fsencode(TMP), b"donn\xe9es-" + name.replace(b"\x01", b"_") + b".csv")
    with open(f_name, "wb") as f:
        f.write(Q_CSV)
    rc, out, err = picture_bytes(["plot", "--from", "quat-wxyz", "--to", "rotvec", f_name])
    root = parse_both(out, f"plot {f_name!r}") if check(rc == 0, f"plot {f_name!r}: {rc} {err}") else None
    if root is not None:
        check(root.find(NS + "title").text.endswith(" of " + xml_text(f_name)),
              f"plot {f_name!r}: the default title names the file as {xml_text(f_name)!r}")
# draw: every picture it makes parses with both parsers too (its text is numbers and names).
for args in (["--from", "euler-ZYX", "--deg", "30", "45", "60"], ["--from", "rpy", "--deg", "--steps", "ZYX", "10", "90", "20"],
             ["--from", "quat-wxyz", "--normalize", "2", "0", "0", "0"], ["--from", "matrix", "--project", "--steps", "zxz",
                                                                          "1", "0", "0", "0", "1", "0", "0", "0", "1.0001"]):
    rc, out, err = picture_bytes(["draw", *args])
    if check(rc == 0, f"draw {args}: {rc} {err}"):
        parse_both(out, f"draw {args}")


def series_pieces(root, n):
    g = by_id(root, f"series-{n}")
    if g is None:
        return [], []
    seg = [p for p in g.iter(NS + "polyline") if has_class(p, "segment")]
    wrap = [p for p in g.iter(NS + "polyline") if has_class(p, "wrap")]
    return seg, wrap


def points(p):
    return [tuple(map(float, q.split(","))) for q in p.get("points").split()]


# Euler ZYX in degrees in and out: the canonical angles come back as given (§2 ranges), so the
# picture's content is known row by row. Yaw wraps from 179° to -171° (rows 3 -> 4) and from
# -175° to 175° (rows 8 -> 9); pitch reaches 85° (within the 10° band) on rows 12-13 and 90°
# (gimbal lock) on row 15, 89.5° on row 16.
rows = [(160, 0, 5), (170, 5, 10), (179, 10, 15), (-171, 15, 20), (-161, 20, 25), (-170, 25, 30), (-172, 30, 35),
        (-175, 35, 40), (175, 40, 45), (170, 45, 50), (150, 60, 40), (140, 85, 30), (130, 85, 20), (120, 70, 10),
        (0, 90, 5), (100, 89.5, 0), (90, 60, -10), (80, 30, -20)]
csv_text = "t,yaw,pitch,roll\n" + "".join(f"{0.5 * i:g},{y},{p},{r}\n" for i, (y, p, r) in enumerate(rows))
root = svg_of("plot", "--from", "euler-ZYX", "--to", "euler-ZYX", "--deg", "--columns", "yaw,pitch,roll", "--time",
              "t", "-", stdin=csv_text)
if root is not None:
    legend = [t.text for t in root.iter(NS + "text") if has_class(t, "legend-entry")]
    check(legend[:3] == ["ZYX_1_deg (about Z)", "ZYX_2_deg (about Y)", "ZYX_3_deg (about X)"], f"plot legend {legend}")
    check("near gimbal lock" in legend and "at gimbal lock" in legend, f"plot legend has the lock entries {legend}")
    seg, wrap = series_pieces(root, 1)
    check(len(wrap) == 2 and len(seg) == 3, f"yaw: two wraps -> 3 pieces + 2 wrap pieces, got {len(seg)} + {len(wrap)}")
    area = by_id(root, "axes").find(f".//*[@class='plot-area']")
    T, B = float(area.get("y")), float(area.get("y")) + float(area.get("height"))
    L, Rr = float(area.get("x")), float(area.get("x")) + float(area.get("width"))
    for w in wrap:
        ys = [p[1] for p in points(w)]
        check(min(ys) < T or max(ys) > B, f"a wrap piece leaves the plot area (clipped at ±180°): {ys}")
    if len(seg) == 3:
        # No piece crosses more than half the plot height between neighbours (no vertical jump).
        for s in seg:
            ps = points(s)
            check(all(abs(a[1] - b[1]) < (B - T) / 2 for a, b in zip(ps, ps[1:])), "no jump across the plot in a piece")
        # The first piece ends past the top edge (179° + the step to 189°), the second starts at -171°.
        yscale = (B - T) / 360
        check(abs(points(seg[0])[-1][1] - (B - (189 + 180) * yscale)) < 2e-3, "yaw leaves at +180°, towards 189°")
        check(abs(points(seg[1])[0][1] - (B - (-171 + 180) * yscale)) < 2e-3, "yaw comes back at -171°")
    seg2, wrap2 = series_pieces(root, 2)
    check(len(seg2) == 1 and len(wrap2) == 0, f"pitch: one piece, no wraps: {len(seg2)}, {len(wrap2)}")
    # x: time 0 .. 8.5 mapped to the plot width.
    xs = [p[0] for p in points(seg2[0])] if seg2 else []
    check(len(xs) == len(rows) and abs(xs[0] - L) < 2e-3 and abs(xs[-1] - Rr) < 2e-3, "time maps to the plot width")
    bands = [r for r in root.iter(NS + "rect") if has_class(r, "lock-band")]
    check(len(bands) == 2, f"two lock neighbourhoods shaded (rows 12-13 and 15-16), got {len(bands)}")
    marks = [r for r in root.iter(NS + "rect") if has_class(r, "lock-mark")]
    check(len(marks) == 1, f"one run of rows at gimbal lock (row 15), got {len(marks)}")
    if len(bands) == 2:
        xscale = (Rr - L) / 8.5
        x_a, w_a = float(bands[0].get("x")), float(bands[0].get("width"))
        check(abs(x_a - (L + 5.25 * xscale)) < 2e-3 and abs(w_a - 1.0 * xscale) < 2e-3,
              f"the first band covers t = 5.5 .. 6 and half a step each side: {x_a}, {w_a}")
    ylabels = [t.text for t in root.iter(NS + "text") if has_class(t, "y-tick-label")]
    check(ylabels == ["−180°", "−90°", "0°", "90°", "180°"], f"y ticks in degrees: {ylabels}")
    xl = by_id(root, "axes").find(".//*[@class='x-label']")
    check(xl is not None and xl.text == "time: t", "x axis label names the time column")
    yl = by_id(root, "axes").find(".//*[@class='y-label']")
    check(yl is not None and yl.text == "angle (deg)", "y axis label with the unit")
    check(len([t for t in root.iter(NS + "text") if has_class(t, "x-tick-label")]) >= 4, "x ticks")

# Radians, row numbers, a quaternion output: q about z from 170° to 190° flips to -q at 180°
# (canonical w >= 0, §4), which breaks every line once.
qrows = []
for deg in range(170, 192, 2):
    h = deg * D / 2
    qrows.append((math.cos(h), 0.0, 0.0, math.sin(h)))
qcsv = "qw,qx,qy,qz\n" + "".join(",".join(repr(c) for c in q) + "\n" for q in qrows)
root = svg_of("plot", "--from", "quat-wxyz", "--to", "quat-wxyz", "-", stdin=qcsv)
if root is not None:
    for n in range(1, 5):
        seg, wrap = series_pieces(root, n)
        check(len(seg) == 2 and len(wrap) == 0, f"quaternion component {n}: one break at the flip, {len(seg)} pieces")
    check(by_id(root, "axes").find(".//*[@class='x-label']").text == "row", "x axis: the row number")
    check(not [r for r in root.iter(NS + "rect") if has_class(r, "lock-band")], "no lock shading for quaternions")

root = svg_of("plot", "--from", "euler-ZYX", "--to", "rpy", "--columns", "2,3,4", "-", stdin="t,a,b,c\n0,0.1,0.2,0.3\n1,3.1,0.2,0.3\n2,-3.1,0.2,0.3\n")
if root is not None:
    ylabels = [t.text for t in root.iter(NS + "text") if has_class(t, "y-tick-label")]
    check(ylabels == ["−π", "−π/2", "0", "π/2", "π"], f"y ticks in radians: {ylabels}")
    seg, wrap = series_pieces(root, 3)  # yaw (rpy's third value) wraps from 3.1 to -3.1
    check(len(wrap) == 1, f"rpy yaw wraps once: {len(wrap)}")

# Bad rows: fail (exit 3, line number), nan (a gap), skip (left out).
bad = "qw,qx,qy,qz\n1,0,0,0\n0.9,0,0,0\n1,0,0,0\n1,0,0,0\n"
rc, out, err = run("plot", "--from", "quat-wxyz", "--to", "rotvec", "-", stdin=bad)
check(rc == 3 and "line 3" in err and out == "", f"plot --on-error fail: exit 3 naming line 3: {rc} {err.strip()}")
root = svg_of("plot", "--from", "quat-wxyz", "--to", "rotvec", "--on-error", "nan", "-", stdin=bad)
if root is not None:
    seg, _ = series_pieces(root, 1)
    dots = [c for c in by_id(root, "series-1").iter(NS + "circle")]
    check(len(seg) == 1 and len(dots) == 1, f"--on-error nan: a gap at row 2 (a lone point, then a piece): {len(seg)} {len(dots)}")
root = svg_of("plot", "--from", "quat-wxyz", "--to", "rotvec", "--on-error", "skip", "-", stdin=bad)
if root is not None:
    seg, _ = series_pieces(root, 1)
    check(len(seg) == 1 and len(points(seg[0])) == 3, "--on-error skip: the row is left out")
out_svg = os.path.join(TMP, "plot.svg")
rc, out, err = run("plot", "--from", "quat-wxyz", "--to", "rotvec", "-", "-o", out_svg, *(["--png"] if HAVE_RSVG else []),
                   stdin=bad.replace("0.9", "1"))
check(rc == 0 and os.path.exists(out_svg) and (not HAVE_RSVG or os.path.exists(os.path.join(TMP, "plot.png"))),
      f"plot -o [--png]: {rc} {err}")
rc, out, err = run("plot", "--from", "quat-wxyz", "--to", "rotvec", "--time", "nope", "-", stdin="qw,qx,qy,qz\n1,0,0,0\n")
check(rc == 2, f"--time with an unknown column is a usage error: {rc} {err.strip()}")

finish()
