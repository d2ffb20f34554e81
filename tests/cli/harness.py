"""What every CLI test script shares: the rotkit executable named on the command line (run through
the emulator in ROTKIT_EMULATOR when set: a cross build's tests under qemu-user), check()
(counts each check; records and prints a failure), run() (exit code, stdout, stderr of one
rotkit invocation), no_constant() (json.loads' parse_constant that refuses NaN and Infinity,
which are not JSON) and finish() (the summary line and the exit status)."""
import os
import shlex
import subprocess
import sys

if len(sys.argv) != 2:
    print(f"usage: {os.path.basename(sys.argv[0])} path/to/rotkit", file=sys.stderr)
    sys.exit(2)
ROTKIT = os.path.abspath(sys.argv[1])
ROTKIT_CMD = [*shlex.split(os.environ.get("ROTKIT_EMULATOR", "")), ROTKIT]

failures = []
_checks = 0


def check(cond, what):
    global _checks
    _checks += 1
    if not cond:
        failures.append(what)
        print("FAIL:", what)
    return cond


def run(*args, stdin=None, env=None):
    p = subprocess.run([*ROTKIT_CMD, *[str(a) for a in args]], input=stdin, capture_output=True, text=True, timeout=60,
                       env=env)
    return p.returncode, p.stdout, p.stderr


def no_constant(name):
    raise ValueError("non-standard JSON constant " + name)


def finish():
    print(f"{_checks} checks, {len(failures)} failed")
    sys.exit(1 if failures else 0)
