"""The Python module's promises about how array calls reach the batch engine, observed from outside:
C-contiguous float64 input is used in place (no copy), other dtypes and layouts are converted
once, and the GIL is released while the C++ work runs."""
import threading
import time
import tracemalloc

import numpy as np
import pytest

import rotkit
from conftest import random_quats

N = rotkit.native
ELEMENTS = 100_000


def peak_doubles_per_element(call):
    """Peak memory traced during call() (numpy registers its buffers with tracemalloc), in
    doubles per element."""
    tracemalloc.start()
    tracemalloc.reset_peak()
    try:
        call()
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    return peak / (8 * ELEMENTS)


@pytest.fixture(scope="module")
def quats():
    q = random_quats(ELEMENTS, seed=12)
    return q / np.linalg.norm(q, axis=1)[:, None]


def test_contiguous_float64_input_is_not_copied(quats):
    # quat_to_matrix allocates its output (9 doubles) and a status byte per element; a copy of
    # the input would add 4 doubles per element.
    used = peak_doubles_per_element(lambda: N.quat_to_matrix(quats))
    assert 9 <= used < 9 + 2, used
    # The measurement sees a copy when there is one: float32 and Fortran-ordered input are
    # converted once (4 more doubles per element), and not more than once.
    for converted in (quats.astype(np.float32), np.asfortranarray(quats)):
        used = peak_doubles_per_element(lambda: N.quat_to_matrix(converted))
        assert 9 + 4 <= used < 9 + 4 + 2, (converted.dtype, used)


def test_rotation_methods_work_on_the_stored_quaternions(quats):
    r = rotkit.Rotation.from_quat(quats)
    # 3 angles per element plus the status and lock bytes: the stored quaternions are not copied.
    assert peak_doubles_per_element(lambda: r.as_euler("ZYX")) < 3 + 2
    assert peak_doubles_per_element(lambda: r.as_matrix()) < 9 + 2
    assert peak_doubles_per_element(lambda: r.as_rotvec()) < 3 + 2


def test_gil_is_released_during_batch_work():
    # A batch call long enough to span many GIL switch intervals (5 ms); while it runs in a
    # worker thread, the main thread keeps executing Python only if the call released the GIL.
    q = random_quats(2_000_000, seed=13)
    q /= np.linalg.norm(q, axis=1)[:, None]
    span = {}

    def work():
        span["start"] = time.perf_counter()
        for _ in range(3):
            N.quat_to_euler(q, "ZYX")
        span["end"] = time.perf_counter()

    worker = threading.Thread(target=work)
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
    worker.join()
    start, end = span["start"], span["end"]
    margin = 0.1 * (end - start)
    inside = [t for t in ticks if start + margin < t < end - margin]
    # With the GIL held for the whole call, no tick could fall inside the call (a Python loop
    # iteration takes well under a microsecond, the calls tens of milliseconds).
    assert len(inside) > 1000, (len(inside), end - start)
