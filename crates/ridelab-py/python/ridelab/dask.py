"""A sweep on a Dask cluster: the grid split into shards, each run by the Rust kernel inside a
worker, joined on the client by ``ridelab merge`` into the rows (and Parquet) of one local run.

>>> from dask.distributed import Client, LocalCluster          # doctest: +SKIP
>>> client = Client(LocalCluster(n_workers=2, threads_per_worker=1))  # doctest: +SKIP
>>> df = ridelab.dask.sweep(client, None, {"control.smc.k": [10, 35, 100]}, roads=["paved"])  # doctest: +SKIP

On Slurm, PBS or LSF the client is the same over ``dask_jobqueue`` (``SLURMCluster``); see the
README.
"""

import math as _math
import os as _os
import tempfile as _tempfile
from typing import Dict, Iterable, Optional

from . import Scenario, _axes, _core, _grid, _scenario

__all__ = ["sweep"]

# The grid's defaults where a keyword is left out, as the command line's.
_DEFAULT_CELLS = {"roads": 2, "speeds": 1, "driver_masses": 2}


def _run_shard(toml: str, args, index: int, count: int):
    """In a worker: shard ``index``/``count`` into a scratch directory; its manifest and the files
    it lists (the rows and the summary, whose SHA-256 the merge checks), as bytes by name."""
    import json as _json

    axes, lists, seeds, duration_s, threads, kernel = args
    with _tempfile.TemporaryDirectory(prefix="ridelab-shard-") as d:
        out = _os.path.join(d, "part")
        _core.sweep(Scenario(toml)._s, axes, *lists, seeds, duration_s, threads, None, (index, count), kernel, out)
        files = {}
        with open(_os.path.join(out, "sweep.shard.json"), "rb") as f:
            files["sweep.shard.json"] = f.read()
        for entry in _json.loads(files["sweep.shard.json"])["files"]:
            with open(_os.path.join(out, entry["name"]), "rb") as f:
                files[entry["name"]] = f.read()
    return index, files


def sweep(client, scenario=None, grid: Optional[Dict[str, Iterable[float]]] = None, controllers=None,
          roads=None, speeds=None, driver_masses=None, seeds: int = 2, duration_s: float = 60.0,
          chunks: Optional[int] = None, threads_per_chunk: int = 1, parquet=None, kernel: str = "auto"):
    """:func:`ridelab.sweep` on the cluster of ``client`` (a ``dask.distributed.Client``), the same
    keywords; the same DataFrame, row for row and bit for bit, and with ``parquet`` the same
    file. ``chunks`` (default: 4 per worker, at most the grid's cells) shards are run by the
    workers, each on ``threads_per_chunk`` threads; the client joins them with ``ridelab merge``."""
    import pandas as pd

    s = _scenario(scenario)
    grid = {k: ([v] if isinstance(v, (int, float)) else list(v)) for k, v in (grid or {}).items()}
    cells = int(seeds) * _math.prod(len(v) for v in grid.values())
    for name, v in [("roads", roads), ("speeds", speeds), ("driver_masses", driver_masses)]:
        cells *= _DEFAULT_CELLS[name] if v is None else len(list(v))
    if chunks is None:
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        chunks = 4 * workers
    chunks = max(1, min(int(chunks), cells))
    args = (_axes(grid), _grid(controllers, roads, speeds, driver_masses), int(seeds), float(duration_s),
            int(threads_per_chunk), str(kernel))
    toml = s.to_toml()
    futures = [client.submit(_run_shard, toml, args, i, chunks, pure=False) for i in range(1, chunks + 1)]
    parts = client.gather(futures)
    with _tempfile.TemporaryDirectory(prefix="ridelab-merge-") as d:
        dirs = []
        for index, files in parts:
            part = _os.path.join(d, f"part{index}")
            _os.makedirs(part)
            for name, data in files.items():
                with open(_os.path.join(part, _os.path.basename(name)), "wb") as f:
                    f.write(data)
            dirs.append(part)
        rows = _core.merge(dirs, None if parquet is None else str(parquet))
    return pd.DataFrame(rows)
