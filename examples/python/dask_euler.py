"""Quaternions to Euler angles for data that outgrows one machine: a chunked dask.array on a
dask.distributed cluster, each chunk converted by rotkit's batch engine in a worker process.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/dask_euler.py

(or without PYTHONPATH after `pip install --no-build-isolation .`, docs/python.md). The
example makes a LocalCluster of two worker processes; for a real cluster, pass the
scheduler's address to Client() instead, with rotkit installed on every worker. Each worker
runs rotkit on its chunks with the GIL released; rotkit.set_threads() chooses threads per
worker (1 here: the cluster's processes already use the cores).

Quaternions are scalar last (x, y, z, w), as rotkit.Rotation and scipy take them; angles come
out in the sequence's written order, in radians.
"""
import numpy as np

import dask.array as da
from dask.distributed import Client, LocalCluster

import rotkit


def euler_of_quat_block(block, seq, mount=None):
    """Euler angles (n, 3) of a chunk of quaternions (n, 4); `mount` (a rotkit.Rotation, sent
    to the workers by pickling) is composed on the right first, e.g. a sensor's mounting."""
    r = rotkit.Rotation.from_quat(block)
    if mount is not None:
        r = r * mount
    return r.as_euler(seq)


def quat_to_euler(q, seq, mount=None):
    """Lazily: the dask.array (n, 3) of Euler angles of the dask.array q (n, 4), chunked by rows
    only (each chunk's rows must hold whole quaternions)."""
    if q.chunks[1] != (4,):
        q = q.rechunk({1: 4})
    return q.map_blocks(euler_of_quat_block, seq, mount, chunks=(q.chunks[0], (3,)), dtype=np.float64)


def main():
    rng = np.random.default_rng(0)
    n = 2_000_000
    q = da.from_array(rng.normal(size=(n, 4)), chunks=(250_000, 4))
    mount = rotkit.Rotation.from_euler("z", 90, degrees=True)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        euler = quat_to_euler(q, "ZYX", mount).compute()
        print(f"{n} quaternions -> Euler angles ZYX on {len(client.scheduler_info()['workers'])} workers")
    expected = (rotkit.Rotation.from_quat(q.compute()) * mount).as_euler("ZYX")
    print("max difference from the in-memory conversion:", np.abs(euler - expected).max())


if __name__ == "__main__":
    main()
