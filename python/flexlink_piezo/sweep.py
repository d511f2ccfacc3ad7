"""A grid of experiments, serially or on a dask.distributed cluster.

Each task is a chunk of consecutive points. A worker process unpacks the FMU once (cached by the
file's SHA-256, which the client sends along so a worker never runs a different FMU than asked)
and runs its chunks on one instance per worker thread, with fmi2Reset between runs. A point that
fails — a value the FMU refuses, a diverging run — becomes a row with its message in `error`;
the others go on.
"""

from __future__ import annotations

import atexit
import itertools
import math
import os
import threading
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeAlias

import pandas as pd

from .metrics import METRICS, metrics as run_metrics
import fmpy

from .plant import Plant, PlantInstance, SimulationError, check_parameter, default_fmu, file_digest
from .scenario import SCENARIO_KEYS, Scenario

if TYPE_CHECKING:
    # Imported when a sweep starts (it takes seconds); named here for the annotations only.
    import distributed

#: A study's points: parameter (or `SCENARIO_KEYS`) names to a value or a list of values, whose
#: Cartesian product is the grid; or the points themselves, as a DataFrame or rows.
Grid: TypeAlias = Mapping[str, Any] | pd.DataFrame | Iterable[Mapping[str, Any]]

#: Chunks per worker when no chunk size is given: enough to balance uneven runs, few enough
#: that the per-task overhead stays small against the runs.
CHUNKS_PER_WORKER = 4

_PLANTS: dict[str, Plant] = {}
# One instance per worker thread and FMU, kept from chunk to chunk (reset between runs): making
# an FMU2Slave loads the library and looks up every function, which costs more than a short run.
_LOCAL = threading.local()


@atexit.register
def _remove_unpacked():
    for plant in _PLANTS.values():
        plant.close()


#: Dask settings of the clusters this package starts. The workers' statistical profiler
#: samples the running task's Python stack every 10 ms; a run is one long Python loop over FMI
#: calls, so the samples cost it 15–20 % of its time (measured: 2.01 against 2.39 runs/s on one
#: worker, python/benchmarks/sweep_bench.py), for a profile nobody looks at here.
WORKER_CONFIG = {"distributed.worker.profile.enabled": False}


def local_cluster(n_workers: int) -> distributed.LocalCluster:
    """A `LocalCluster` of `n_workers` single-threaded worker processes with `WORKER_CONFIG`
    (the nannies hand the configuration in force to the processes they start)."""
    import dask
    from distributed import LocalCluster

    with dask.config.set(WORKER_CONFIG):
        return LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                            dashboard_address=None)


def grid_points(grid: Grid) -> pd.DataFrame:
    """A DataFrame of points: a dict of lists as their Cartesian product (the first key varies
    slowest), or a DataFrame (or list of dicts) taken as it is."""
    if isinstance(grid, pd.DataFrame):
        points = grid.reset_index(drop=True)
    elif isinstance(grid, dict):
        keys = list(grid)
        values = [list(v) if isinstance(v, (list, tuple, range)) or hasattr(v, "tolist")
                  else [v] for v in grid.values()]
        points = pd.DataFrame(list(itertools.product(*values)), columns=keys)
    else:
        points = pd.DataFrame(list(grid))
    if points.empty:
        raise ValueError("the grid has no points")
    return points


def _check_names(points: pd.DataFrame, md) -> None:
    for name in points.columns:
        if name not in SCENARIO_KEYS:
            check_parameter(md, name)


def _run_one(inst: PlantInstance, point: dict, scenario: Scenario, wanted: list[str]) -> dict:
    row = dict.fromkeys(wanted, math.nan)
    try:
        sc, parameters = scenario.with_point(point)
        df = inst.simulate(parameters, sc.stop_time, sc.step, sc.move(), sc.controller())
        m = run_metrics(df, move_end=sc.move_duration)
        row.update({k: m[k] for k in wanted})
        row["error"] = ""
    except (SimulationError, ValueError) as e:
        row["error"] = str(e)
    except Exception as e:  # noqa: BLE001 - one bad point must not sink the chunk
        row["error"] = f"{type(e).__name__}: {e}"
    return row


def run_points(plant: Plant, points: list[dict[str, Any]], scenario: Scenario,
               wanted: list[str], inst: PlantInstance | None = None
               ) -> list[dict[str, Any]] | tuple[list[dict[str, Any]], PlantInstance]:
    """Runs the points in order on one instance (reset between runs); one result row each.

    With `inst` given, runs on it and returns it (or its replacement) open as `(rows, inst)`;
    else makes one and frees it at the end.
    """
    own = inst is None
    inst = plant.instance() if own else inst
    rows = []
    try:
        for point in points:
            row = _run_one(inst, point, scenario, wanted)
            rows.append(row)
            if row["error"]:
                # A refused run may leave the instance unusable: a new one for the next point.
                inst.close()
                inst = plant.instance()
    except BaseException:
        inst.close()
        raise
    if own:
        inst.close()
        return rows
    return rows, inst


def _worker_plant(path: str, digest: str, shipped: bool) -> Plant:
    plant = _PLANTS.get(digest)
    if plant is None:
        if shipped:
            from distributed import get_worker

            path = os.path.join(get_worker().local_directory, os.path.basename(path))
        found = file_digest(path)
        if found != digest:
            raise RuntimeError(
                f"the FMU at {path} on this worker is not the client's (SHA-256 {found[:12]}…, "
                f"expected {digest[:12]}…): make the same file visible, or ship it"
            )
        plant = _PLANTS[digest] = Plant(path)
    return plant


def _run_chunk(path, digest, shipped, points, scenario, wanted):
    """The task: a chunk of points on this worker's unpacked FMU and its instance."""
    plant = _worker_plant(path, digest, shipped)
    instances = _LOCAL.__dict__.setdefault("instances", {})
    inst = instances.pop(digest, None) or plant.instance(f"sweep_{threading.get_ident()}")
    rows, instances[digest] = run_points(plant, points, scenario, wanted, inst=inst)
    return rows


def _chunks(records: list[dict], size: int) -> list[list[dict]]:
    return [records[i : i + size] for i in range(0, len(records), size)]


def sweep(
    grid: Grid,
    metrics: list[str] | None = None,
    client: distributed.Client | str | None = None,
    fmu: str | os.PathLike[str] | None = None,
    scenario: Scenario | None = None,
    out: str | os.PathLike[str] | None = None,
    chunk_size: int | None = None,
    ship_fmu: bool = False,
    progress: bool = False,
) -> pd.DataFrame:
    """Runs every point of `grid` and returns one row per point: its values, the `metrics`
    (default all of `flexlink_piezo.METRICS`) and `error` ("" for a run that succeeded).

    `client`: a `distributed.Client`, a scheduler address ("tcp://host:8786"), or None for a
    `LocalCluster` of one single-threaded worker process per core, closed at the end.
    `fmu`: the plant FMU's path (default `default_fmu()`); every worker must see it at the same
    path, unless `ship_fmu` uploads it to each worker (`Client.upload_file`). A point's keys are
    FMU parameter names or `SCENARIO_KEYS`; the rest of each run comes from `scenario`.
    `out`: a Parquet file to write the results to. `progress`: a tqdm bar on stderr.
    """
    from distributed import Client, as_completed

    wanted = list(METRICS if metrics is None else metrics)
    unknown = [m for m in wanted if m not in METRICS]
    if unknown:
        raise ValueError(f"unknown metrics {unknown}: choose from {METRICS}")
    scenario = scenario or Scenario()
    points = grid_points(grid)
    path = Path(fmu) if fmu is not None else default_fmu()
    if not path.is_file():
        raise FileNotFoundError(f"no FMU at {path} (build it with `cargo fmu build`)")
    _check_names(points, fmpy.read_model_description(str(path)))  # before any worker starts
    digest = file_digest(path)
    records = points.to_dict("records")

    cluster = None
    own_client = client is None or isinstance(client, str)
    if client is None:
        cluster = local_cluster(os.cpu_count() or 1)
        client = Client(cluster)
    elif isinstance(client, str):
        client = Client(client)
    try:
        if ship_fmu:
            client.upload_file(str(path), load=False)
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        size = chunk_size or max(1, math.ceil(len(records) / (workers * CHUNKS_PER_WORKER)))
        chunks = _chunks(records, size)
        futures = [
            client.submit(_run_chunk, str(path.resolve()), digest, ship_fmu, chunk, scenario,
                          wanted, pure=False)
            for chunk in chunks
        ]
        index = {f.key: i for i, f in enumerate(futures)}
        results: list[list[dict] | None] = [None] * len(chunks)
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(total=len(records), unit="run", desc="sweep")
        try:
            for future in as_completed(futures):
                i = index[future.key]
                results[i] = future.result()
                if bar is not None:
                    bar.update(len(chunks[i]))
        finally:
            if bar is not None:
                bar.close()
    finally:
        if own_client:
            client.close()
        if cluster is not None:
            cluster.close()
    rows = [row for chunk in results for row in chunk]
    table = pd.concat([points, pd.DataFrame(rows, columns=wanted + ["error"])], axis=1)
    if out is not None:
        table.to_parquet(out, index=False)
    return table


def sweep_serial(
    grid: Grid,
    metrics: list[str] | None = None,
    fmu: str | os.PathLike[str] | Plant | None = None,
    scenario: Scenario | None = None,
) -> pd.DataFrame:
    """The same table as `sweep`, run in this process on one instance (no Dask)."""
    wanted = list(METRICS if metrics is None else metrics)
    points = grid_points(grid)
    plant = Plant(fmu)
    try:
        _check_names(points, plant.md)
        rows = run_points(plant, points.to_dict("records"), scenario or Scenario(), wanted)
    finally:
        plant.close()
    return pd.concat([points, pd.DataFrame(rows, columns=wanted + ["error"])], axis=1)
