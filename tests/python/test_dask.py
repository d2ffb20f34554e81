"""Dask: a chunked dask.array of quaternions converted to Euler angles with
map_blocks on a dask.distributed LocalCluster of worker processes, against the in-memory
conversion; rotkit's objects and functions travel to the workers by pickling."""
import importlib.util
import pathlib
import pickle
import sys

import numpy as np
import pytest

import rotkit
from conftest import random_quats

da = pytest.importorskip("dask.array")
distributed = pytest.importorskip("dask.distributed")

EXAMPLE = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python" / "dask_euler.py"


def load_example():
    # Imported under its file's name, the name Client.upload_file gives it on the workers.
    spec = importlib.util.spec_from_file_location(EXAMPLE.stem, EXAMPLE)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod
    spec.loader.exec_module(mod)
    return mod


def test_functions_and_objects_pickle():
    r = rotkit.Rotation.from_quat(random_quats(5))
    for f in (rotkit.Rotation.from_quat, rotkit.native.quat_to_euler, rotkit.Rotation.as_euler, rotkit.native.slerp):
        assert pickle.loads(pickle.dumps(f)) == f
    s = rotkit.Slerp([0, 1, 2, 3, 4], r)
    np.testing.assert_array_equal(pickle.loads(pickle.dumps(s))(2.5).as_quat(), s(2.5).as_quat())


def test_map_blocks_on_local_cluster():
    ex = load_example()
    q_np = random_quats(120_000, seed=3)
    q = da.from_array(q_np, chunks=(25_000, 4))  # 5 chunks, the last one short
    mount = rotkit.Rotation.from_euler("xyz", [10, 20, 30], degrees=True)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  silence_logs=40) as cluster, distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        client.upload_file(str(EXAMPLE))  # the example's functions, importable on the workers
        euler = ex.quat_to_euler(q, "ZYX", mount)
        assert euler.chunks == ((25_000,) * 4 + (20_000,), (3,))
        got = euler.compute()
        # the workers are other processes with rotkit imported there
        pids = client.run(lambda: __import__("os").getpid())
        assert len(set(pids.values())) == 2
        levels = client.run(lambda: __import__("rotkit").native.simd_level())
        assert set(levels.values()) == {rotkit.native.simd_level()}
    expected = (rotkit.Rotation.from_quat(q_np) * mount).as_euler("ZYX")
    np.testing.assert_array_equal(got, expected)
    assert got.shape == (120_000, 3) and got.dtype == np.float64
