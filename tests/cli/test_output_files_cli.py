#!/usr/bin/env python3
"""The output-file rule of every subcommand that writes a file (`batch -o`, `draw -o`, `plot -o`,
`draw -o NAME.png`), driven as a user would: what happens to the destination for each kind of
file it can be, on success, on failure and on signals.

Usage: python3 tests/cli/test_output_files_cli.py path/to/rotkit

The rule (docs/bad-input.md, "Output files"): a regular file or a new name is replaced
atomically through a temporary file in its directory (any name the file system accepts, mode
and owner kept); a symbolic link is followed and its target replaced, the link kept; a device,
FIFO or /dev/stdout-like link is written straight through; a failed or interrupted run leaves
an existing destination as it was and no temporary file (signals: the process ends by the same
signal, status 128 + signal). Devices are never put at risk: as root (where a regression could
replace /dev/null by a file) the device checks use private device nodes made with mknod.
Standard library only; prints every failed check and exits non-zero if there was any.
"""

import os
import resource
import shutil
import signal
import stat
import subprocess
import tempfile
import threading
import time

from harness import ROTKIT_CMD, check, failures, finish

os.umask(0o022)
TMP = tempfile.mkdtemp(prefix="rotkit-output-test-")
SCRATCH = os.path.join(TMP, "scratch")  # TMPDIR of every run: the PNG converter's scratch files
os.mkdir(SCRATCH)
ROOT = os.geteuid() == 0
NAME_MAX = os.pathconf(TMP, "PC_NAME_MAX")

# A stand-in for rsvg-convert (called as PROGRAM -f png -o OUT IN): a PNG signature, then the SVG.
# With ROTKIT_TEST_CONVERTER_PID set it writes its pid there and sleeps first (the signal tests).
CONVERTER = os.path.join(TMP, "fake-converter.sh")
with open(CONVERTER, "w") as f:
    f.write('#!/bin/sh\n'
            'if [ -n "$ROTKIT_TEST_CONVERTER_PID" ]; then echo $$ > "$ROTKIT_TEST_CONVERTER_PID"; exec sleep 60; fi\n'
            'printf \'\\211PNG\\r\\n\\032\\n\' > "$4" && cat "$5" >> "$4"\n')
os.chmod(CONVERTER, 0o755)
ENV = dict(os.environ, TMPDIR=SCRATCH, ROTKIT_SVG_TO_PNG=CONVERTER)

IN_CSV = os.path.join(TMP, "in.csv")
with open(IN_CSV, "w") as f:
    f.write("qx,qy,qz,qw\n" + "".join(f"0,0,{k / 1000},{(1 - (k / 1000) ** 2) ** 0.5}\n" for k in range(300)))


def rk(args, stdout=subprocess.PIPE, stdin=subprocess.DEVNULL, env=None, preexec_fn=None, timeout=60):
    p = subprocess.run([*ROTKIT_CMD, *args], stdin=stdin, stdout=stdout, stderr=subprocess.PIPE,
                       env=env or ENV, preexec_fn=preexec_fn, timeout=timeout)
    return p.returncode, p.stdout, p.stderr.decode(errors="replace")


# Each subcommand that writes a file: its arguments for destination OUT, and the name suffix.
COMMANDS = {
    "batch": (lambda out: ["batch", "--from", "quat-xyzw", "--to", "quat-wxyz,matrix", IN_CSV, "-o", out], ".csv"),
    "draw": (lambda out: ["draw", "--from", "euler-ZYX", "--deg", "-o", out, "30", "45", "60"], ".svg"),
    "plot": (lambda out: ["plot", "--from", "quat-xyzw", "--to", "rotvec", IN_CSV, "-o", out], ".svg"),
    "draw-png": (lambda out: ["draw", "--from", "euler-ZYX", "--deg", "-o", out, "30", "45", "60"], ".png"),
}


def reference(kind):
    """The bytes the command writes, from its standard output (the PNG: the converter's)."""
    make, _ = COMMANDS[kind]
    rc, out, err = rk(make("-"))
    check(rc == 0, f"{kind} -o -: exit {rc} {err}")
    return b"\x89PNG\r\n\x1a\n" + out if kind == "draw-png" else out


REF = {k: reference(k) for k in COMMANDS}


def leftovers(*dirs):
    """Temporary files of any naming scheme (old ones too) in `dirs` and the scratch directory."""
    found = []
    for d in (*dirs, SCRATCH):
        for name in os.listdir(d):
            if name.startswith(".rotkit-") or "rotkit-tmp" in name or ".tmp-" in name or d == SCRATCH:
                found.append(os.path.join(d, name))
    return found


def read(p):
    with open(p, "rb") as f:
        return f.read()


def fresh_dir(name):
    d = os.path.join(TMP, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    return d


for kind, (make, ext) in COMMANDS.items():
    ref = REF[kind]
    d = fresh_dir(kind)

    # ---- a new name and existing regular files: replaced, mode (and owner) kept ----
    out = os.path.join(d, "new" + ext)
    rc, _, err = rk(make(out))
    check(rc == 0 and read(out) == ref, f"{kind}: a new file gets the output: exit {rc} {err}")
    check(stat.S_IMODE(os.stat(out).st_mode) == 0o644, f"{kind}: a new file has 0666 less the umask: "
          f"{oct(os.stat(out).st_mode)}")
    for mode in (0o600, 0o640, 0o755, 0o444):
        out = os.path.join(d, f"mode{mode:o}" + ext)
        with open(out, "wb") as f:
            f.write(b"old contents\n")
        os.chmod(out, mode)
        rc, _, err = rk(make(out))
        got = stat.S_IMODE(os.stat(out).st_mode)
        check(rc == 0 and read(out) == ref and got == mode,
              f"{kind}: an existing file of mode {oct(mode)} is replaced and keeps its mode: exit {rc}, mode {oct(got)} {err}")
    if ROOT:
        out = os.path.join(d, "owned" + ext)
        with open(out, "wb") as f:
            f.write(b"old\n")
        os.chown(out, 4321, 4322)
        os.chmod(out, 0o640)
        rc, _, err = rk(make(out))
        st = os.stat(out)
        check(rc == 0 and (st.st_uid, st.st_gid) == (4321, 4322) and stat.S_IMODE(st.st_mode) == 0o640,
              f"{kind}: as root an existing file keeps its owner and group: {st.st_uid}:{st.st_gid} {err}")
    check(not leftovers(d), f"{kind}: no temporary file left: {leftovers(d)}")

    # ---- symbolic links: followed, the target replaced (mode kept), the link kept ----
    a, b = fresh_dir(kind + "/a"), fresh_dir(kind + "/b")
    target = os.path.join(b, "target" + ext)
    with open(target, "wb") as f:
        f.write(b"old\n")
    os.chmod(target, 0o640)
    link1 = os.path.join(a, "l1" + ext)
    os.symlink("../b/target" + ext, link1)         # relative: from the link's directory
    link2 = os.path.join(d, "l2" + ext)
    os.symlink(os.path.join("a", "l1" + ext), link2)  # a chain of two links
    for link in (link1, link2):
        rc, _, err = rk(make(link))
        check(rc == 0 and os.path.islink(link) and read(target) == ref and
              stat.S_IMODE(os.stat(target).st_mode) == 0o640,
              f"{kind}: -o {os.path.basename(link)} (a link) replaces its target, keeps the link and the mode: "
              f"exit {rc} link {os.path.islink(link)} {err}")
    dangling = os.path.join(d, "dangling" + ext)
    os.symlink("created-by-link" + ext, dangling)
    rc, _, err = rk(make(dangling))
    check(rc == 0 and os.path.islink(dangling) and read(os.path.join(d, "created-by-link" + ext)) == ref,
          f"{kind}: a dangling link creates its target: exit {rc} {err}")
    check(not leftovers(d, a, b), f"{kind}: links: no temporary file left: {leftovers(d, a, b)}")

    # ---- a FIFO: its reader gets the bytes, the FIFO stays ----
    fifo = os.path.join(d, "fifo" + ext)
    os.mkfifo(fifo)
    got = []
    reader = threading.Thread(target=lambda: got.append(read(fifo)), daemon=True)
    reader.start()
    rc, _, err = rk(make(fifo))
    reader.join(10)
    if reader.is_alive():  # nothing opened the FIFO: end the reader's wait
        os.close(os.open(fifo, os.O_WRONLY | os.O_NONBLOCK))
        reader.join(10)
    check(rc == 0 and got == [ref], f"{kind}: a FIFO's reader gets the output: exit {rc}, {len(got[0]) if got else 'nothing'} "
          f"of {len(ref)} bytes {err}")
    check(stat.S_ISFIFO(os.lstat(fifo).st_mode), f"{kind}: the FIFO is still a FIFO")

    # ---- character devices: written through, never replaced ----
    if ROOT:  # private nodes: a regression cannot destroy the machine's /dev/null or /dev/full
        null, full = os.path.join(d, "null" + ext), os.path.join(d, "full" + ext)
        os.mknod(null, 0o666 | stat.S_IFCHR, os.makedev(1, 3))
        os.mknod(full, 0o666 | stat.S_IFCHR, os.makedev(1, 7))
    else:  # not root: /dev is not writable, so not even a regression could replace these
        null, full = "/dev/null", "/dev/full"
    rc, _, err = rk(make(null))
    check(rc == 0 and stat.S_ISCHR(os.lstat(null).st_mode), f"{kind}: -o {null} (a null device): exit {rc}, "
          f"still a device: {stat.S_ISCHR(os.lstat(null).st_mode)} {err}")
    rc, _, err = rk(make(full))
    check(rc == 4 and "No space left on device" in err and stat.S_ISCHR(os.lstat(full).st_mode),
          f"{kind}: -o {full} (a full device): exit 4 with the reason, still a device: exit {rc} {err.strip()}")
    check(not leftovers(d), f"{kind}: devices: no temporary file left: {leftovers(d)}")

    # ---- /dev/fd/N-like links: the process's own descriptor (its offset and append mode) ----
    links = ["/dev/fd/1"] + (["/proc/self/fd/1"] if os.path.isdir("/proc/self/fd") else [])
    if not ROOT:
        links.append("/dev/stdout")  # as root a regression would replace the machine's /dev/stdout
    if kind == "draw-png":
        links = []  # those names do not end in .png: the same as draw
    if os.path.isdir("/proc/self/fd"):
        mine = os.path.join(d, "my-stdout" + ext)
        os.symlink("/proc/self/fd/1", mine)
        links.append(mine)
    for p in links:
        rc, out, err = rk(make(p))
        check(rc == 0 and out == ref, f"{kind}: -o {p} with stdout a pipe: the pipe gets the output: exit {rc} "
              f"{len(out)} of {len(ref)} bytes {err}")
        log = os.path.join(d, "appended.log")
        with open(log, "wb") as f:
            f.write(b"before\n")
        with open(log, "ab") as f:
            rc, _, err = rk(make(p), stdout=f)
        check(rc == 0 and read(log) == b"before\n" + ref,
              f"{kind}: -o {p} with stdout a file opened for appending (>>): appended: exit {rc} {err}")
    check(not leftovers(d), f"{kind}: descriptor links: no temporary file left: {leftovers(d)}")

    # ---- every name the file system accepts ----
    for n in (NAME_MAX, NAME_MAX - 20):
        out = os.path.join(d, "n" * (n - len(ext)) + ext)
        rc, _, err = rk(make(out))
        check(rc == 0 and read(out) == ref, f"{kind}: a {n}-byte file name: exit {rc} {err.strip()}")
        rc, _, err = rk(make(out))
        check(rc == 0 and read(out) == ref, f"{kind}: a {n}-byte file name, replaced: exit {rc} {err.strip()}")
        if os.path.exists(out):
            os.remove(out)
    check(not leftovers(d), f"{kind}: long names: no temporary file left: {leftovers(d)}")

    # ---- directories (usage error, exit 2) and unwritable names (exit 4, nothing created) ----
    sub = fresh_dir(kind + "/dir")
    os.symlink("dir", os.path.join(d, "dir-link"))
    for p in (sub, os.path.join(d, "dir-link")):
        rc, out, err = rk(make(p))
        check(rc == 2 and "is a directory" in err and os.listdir(sub) == [], f"{kind}: -o {p} (a directory): exit {rc} {err.strip()}")
    rc, out, err = rk(make(os.path.join(d, "no-such-dir", "x" + ext)))
    check(rc == 4 and "cannot write" in err and "No such file or directory" in err,
          f"{kind}: -o into a missing directory: exit 4 (writing failed), as for every command: exit {rc} {err.strip()}")

    # ---- failures: an existing destination is left as it was, a new one is not created ----
    precious = os.path.join(d, "precious" + ext)
    with open(precious, "wb") as f:
        f.write(b"precious\n")
    os.chmod(precious, 0o640)
    new = os.path.join(d, "never" + ext)

    def limit_size(ignore):
        def f():
            resource.setrlimit(resource.RLIMIT_FSIZE, (1000, 1000))
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN if ignore else signal.SIG_DFL)
        return f

    for target in (precious, new):
        rc, _, err = rk(make(target), preexec_fn=limit_size(True))
        check(rc == 4 and "File too large" in err, f"{kind}: a write that fails (EFBIG): exit 4 with the reason: exit {rc} {err.strip()}")
        rc, _, err = rk(make(target), preexec_fn=limit_size(False))
        check(rc == -signal.SIGXFSZ, f"{kind}: a write beyond the file size limit: ended by SIGXFSZ: exit {rc} {err.strip()}")
    check(read(precious) == b"precious\n" and stat.S_IMODE(os.stat(precious).st_mode) == 0o640 and not os.path.exists(new),
          f"{kind}: after failed writes the existing file is as it was and no new one exists")
    check(not leftovers(d), f"{kind}: failed writes: no temporary file left: {leftovers(d)}")

# ---- batch: a bad row ----------------------------------------------------------------------
d = fresh_dir("bad-row")
bad_in = os.path.join(d, "bad.csv")
with open(bad_in, "w") as f:
    f.write("qx,qy,qz,qw\n0,0,0,1\n0,0,zero,1\n")
precious = os.path.join(d, "precious.csv")
with open(precious, "wb") as f:
    f.write(b"precious\n")
for target in (precious, os.path.join(d, "never.csv")):
    rc, _, err = rk(["batch", "--from", "quat-xyzw", "--to", "rpy", bad_in, "-o", target])
    check(rc == 3 and "line 3" in err, f"batch bad row: exit 3 naming the line: {rc} {err.strip()}")
check(read(precious) == b"precious\n" and sorted(os.listdir(d)) == ["bad.csv", "precious.csv"],
      f"batch bad row: nothing created or changed: {os.listdir(d)}")

# ---- signals: the temporary file is removed and the process ends by the signal -------------
# A batch run reading a pipe that stays open is blocked with its temporary file in place; the
# signal then comes. Python's returncode -N is the shell's status 128 + N.
STREAM_ARGS = ["batch", "--from", "quat-xyzw", "--to", "quat-wxyz", "--threads", "2", "--block-bytes", "4096", "-"]
ROWS = "".join(f"0,0,{k / 1e4},{(1 - (k / 1e4) ** 2) ** 0.5}\n" for k in range(5000))


def start_stream(out, preexec_fn=None):
    """A batch run writing `out` from a pipe we keep open; returns it once its temporary file exists."""
    p = subprocess.Popen([*ROTKIT_CMD, *STREAM_ARGS, "-o", out], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, env=ENV, preexec_fn=preexec_fn)
    p.stdin.write(("qx,qy,qz,qw\n" + ROWS).encode())
    p.stdin.flush()
    deadline = time.time() + 20
    while time.time() < deadline and not leftovers(os.path.dirname(out)) and p.poll() is None:
        time.sleep(0.02)
    check(leftovers(os.path.dirname(out)) != [], f"batch streaming to {out}: its temporary file exists while it runs")
    return p


d = fresh_dir("signals")
precious = os.path.join(d, "precious.csv")
for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT, signal.SIGUSR1, signal.SIGALRM, signal.SIGPIPE):
    for target in (precious, os.path.join(d, "never.csv")):
        with open(precious, "wb") as f:
            f.write(b"precious\n")
        os.chmod(precious, 0o640)
        p = start_stream(target)
        p.send_signal(sig)
        try:
            p.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            p.kill()
            p.communicate()
        check(p.returncode == -sig, f"batch -o, {signal.Signals(sig).name}: ended by the signal (status 128 + {int(sig)}): "
              f"returncode {p.returncode}")
        check(not leftovers(d), f"batch -o, {signal.Signals(sig).name}: the temporary file is removed: {leftovers(d)}")
        check(read(precious) == b"precious\n" and not os.path.exists(os.path.join(d, "never.csv")),
              f"batch -o, {signal.Signals(sig).name}: the destination is as it was")
# An ignored signal stays ignored (nohup): the run goes on and completes.
p = start_stream(precious, preexec_fn=lambda: signal.signal(signal.SIGHUP, signal.SIG_IGN))
p.send_signal(signal.SIGHUP)
time.sleep(0.2)
p.communicate(timeout=60)
check(p.returncode == 0 and read(precious).count(b"\n") == 5001 and not leftovers(d),
      f"batch -o with SIGHUP ignored: the signal changes nothing: exit {p.returncode}")

# plot reads all its input before it writes: a signal while it reads leaves nothing either.
p = subprocess.Popen([*ROTKIT_CMD, "plot", "--from", "quat-xyzw", "--to", "rotvec", "-", "-o", precious],
                     stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=ENV)
p.stdin.write(("qx,qy,qz,qw\n" + ROWS).encode())
p.stdin.flush()
time.sleep(0.5)
p.send_signal(signal.SIGTERM)
p.communicate(timeout=30)
check(p.returncode == -signal.SIGTERM and read(precious).count(b"\n") == 5001 and not leftovers(d),
      f"plot -o, SIGTERM while reading: ended by it, destination as it was: {p.returncode}")

# draw -o NAME.png and --png: a signal while the converter runs removes the scratch files.
for args in (["-o", os.path.join(d, "pic.png")], ["-o", os.path.join(d, "pic.svg"), "--png"]):
    pidfile = os.path.join(TMP, "converter.pid")
    if os.path.exists(pidfile):
        os.remove(pidfile)
    p = subprocess.Popen([*ROTKIT_CMD, "draw", "--from", "rpy", *args, "0", "0", "0"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, env=dict(ENV, ROTKIT_TEST_CONVERTER_PID=pidfile))
    deadline = time.time() + 20
    while time.time() < deadline and not (os.path.exists(pidfile) and os.path.getsize(pidfile) > 0):
        time.sleep(0.02)
    check(len(os.listdir(SCRATCH)) == 2, f"draw {args}: the converter's two scratch files exist while it runs: "
          f"{os.listdir(SCRATCH)}")
    p.send_signal(signal.SIGINT)
    try:
        p.wait(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
    try:
        with open(pidfile) as f:
            os.kill(int(f.read()), signal.SIGKILL)  # the converter is ours to end (it holds our pipes)
    except (OSError, ValueError):
        pass
    p.communicate(timeout=30)
    check(p.returncode == -signal.SIGINT and os.listdir(SCRATCH) == [] and not os.path.exists(os.path.join(d, "pic.png")),
          f"draw {args}, SIGINT during the conversion: ended by it, scratch files removed, no PNG: {p.returncode} "
          f"{os.listdir(SCRATCH)}")
    check(not leftovers(d), f"draw {args}, SIGINT: no temporary file left: {leftovers(d)}")

if not failures:
    shutil.rmtree(TMP)  # kept for a look when something failed
finish()
