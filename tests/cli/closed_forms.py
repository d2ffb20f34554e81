"""Independent closed forms for the CLI tests (docs/CONVENTIONS.md §1, §2, §5), standard library
only and sharing no code with rotkit. Imported by test_cli.py, test_rates.py and
test_bad_input_cli.py (Python puts a script's own folder on sys.path)."""

import math


def matmul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def transpose(A):
    return [[A[j][i] for j in range(3)] for i in range(3)]


def matvec(A, v):
    return [sum(A[i][k] * v[k] for k in range(3)) for i in range(3)]


def Rx(t):  # CONVENTIONS §1
    c, s = math.cos(t), math.sin(t)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def Ry(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]


def Rz(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


AXIS_R = {"x": Rx, "y": Ry, "z": Rz}


def euler_matrix(seq, angles):
    """CONVENTIONS §2: intrinsic abc = Ra(α) Rb(β) Rc(γ); extrinsic abc = Rc(γ) Rb(β) Ra(α)."""
    Ms = [AXIS_R[ch.lower()](a) for ch, a in zip(seq, angles)]
    if seq.isupper():
        return matmul(matmul(Ms[0], Ms[1]), Ms[2])
    return matmul(matmul(Ms[2], Ms[1]), Ms[0])


def flat(M):
    return [M[i][j] for i in range(3) for j in range(3)]


def max_diff(a, b):
    return max(abs(x - y) for x, y in zip(a, b))
