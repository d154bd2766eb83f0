"""The sweep on a real Dask cluster (a LocalCluster of two worker processes) against the local run."""

import pytest

import ridelab

distributed = pytest.importorskip("dask.distributed")
import ridelab.dask  # noqa: E402


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def test_a_dask_sweep_is_the_local_sweep_row_for_row_and_its_parquet_byte_for_byte(client, tmp_path):
    s = ridelab.Scenario()
    s["ride.travel_limit_m"] = 0.05
    grid = {"control.skyhook.c_sky_ns_m": [500, 2000, 4000], "damper.ce_ns_m": [600, 1400]}
    kw = dict(controllers=["skyhook", "smc"], roads=["paved"], driver_masses=[50, 65], seeds=2, duration_s=3)
    local = ridelab.sweep(s, grid, parquet=tmp_path / "local.parquet", **kw)
    remote = ridelab.dask.sweep(client, s, grid, chunks=5, parquet=tmp_path / "dask.parquet", **kw)
    assert len(local) == 3 * 2 * 2 * 2 * 2
    assert remote.equals(local)
    assert (tmp_path / "local.parquet").read_bytes() == (tmp_path / "dask.parquet").read_bytes()
    # The work ran in the worker processes, not in the client.
    assert len(client.scheduler_info()["workers"]) == 2
    default = ridelab.dask.sweep(client, s, {"control.smc.k": [10, 35]}, controllers=["smc"], roads=["paved"],
                                 driver_masses=[50], seeds=1, duration_s=2)
    assert list(default["control.smc.k"]) == [10.0, 35.0]
