"""A grid of experiments, serially, on a pool of local processes, or on a dask.distributed
cluster.

Each task is a chunk of consecutive points. A worker process unpacks the FMU once — the one
bundled in its own installed package when the client uses its bundled default, else the file at
the client's path or shipped to it — cached by the file's SHA-256, which the client sends along
so a worker never runs a different FMU than asked (one whose bundled FMU differs, another
flexlink_piezo version, refuses, naming both versions), and runs its chunks on one instance per
worker thread, with fmi2Reset between runs. A point that fails — a value the FMU refuses, a
diverging run — becomes a row with its message in `error`; the others go on.
"""

from __future__ import annotations

import atexit
import concurrent.futures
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

from .bundle import FMU_VARIABLE, PLANT_FMU, bundled, locate, missing_file_message, version
from .plant import Plant, PlantInstance, SimulationError, check_parameter, file_digest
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


def local_pool(n_workers: int) -> concurrent.futures.ProcessPoolExecutor:
    """A pool of `n_workers` processes for a sweep on this machine alone, without Dask: no
    scheduler and no client competing with the runs for the cores. The processes are spawned
    (nothing of this process's threads or FMU instances is copied into them); each keeps its
    unpacked FMU and its instance from chunk to chunk, as a Dask worker does."""
    import multiprocessing

    return concurrent.futures.ProcessPoolExecutor(
        max_workers=n_workers, mp_context=multiprocessing.get_context("spawn")
    )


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


#: How a task names the FMU to its worker: ("path", the client's absolute path, which the worker
#: must see too), ("shipped", the file name `Client.upload_file` put in the worker's local
#: directory) or ("bundled", the file name in the worker's own installed package).
Source: TypeAlias = tuple[str, str]


def _source_path(source: Source) -> str:
    kind, where = source
    if kind == "shipped":
        from distributed import get_worker

        return os.path.join(get_worker().local_directory, where)
    if kind == "bundled":
        path = bundled(where)
        if path is None:
            raise RuntimeError(
                f"flexlink_piezo {version()} on this worker bundles no {where} (it runs from "
                f"a checkout's sources): install the client's flexlink_piezo wheel on every "
                f"worker, or ship the FMU"
            )
        return str(path)
    return where


def _worker_plant(source: Source, digest: str, client_version: str) -> Plant:
    plant = _PLANTS.get(digest)
    if plant is None:
        path = _source_path(source)
        found = file_digest(path)
        if found != digest:
            where = (f"bundled with flexlink_piezo {version()} at {path}"
                     if source[0] == "bundled" else f"at {path}")
            raise RuntimeError(
                f"the FMU {where} on this worker is not the client's (SHA-256 {found[:12]}…, "
                f"expected {digest[:12]}… from flexlink_piezo {client_version}): install the "
                f"same flexlink_piezo on every worker, make the same file visible, or ship it"
            )
        plant = _PLANTS[digest] = Plant(path)
    return plant


def _run_chunk(source, digest, client_version, points, scenario, wanted):
    """The task: a chunk of points on this worker's unpacked FMU and its instance."""
    plant = _worker_plant(source, digest, client_version)
    instances = _LOCAL.__dict__.setdefault("instances", {})
    inst = instances.pop(digest, None) or plant.instance(f"sweep_{threading.get_ident()}")
    rows, instances[digest] = run_points(plant, points, scenario, wanted, inst=inst)
    return rows


def _chunks(records: list[dict], size: int) -> list[list[dict]]:
    return [records[i : i + size] for i in range(0, len(records), size)]


def _chunk_size(points: int, workers: int, chunk_size: int | None) -> int:
    return chunk_size or max(1, math.ceil(points / (workers * CHUNKS_PER_WORKER)))


def _collect(futures: dict, as_completed, chunks: list[list[dict]], progress: bool,
             total: int) -> list[list[dict]]:
    """Each chunk's rows, in the chunks' order, as the futures (to their chunk's index)
    complete; a tqdm bar on stderr with `progress`."""
    results: list[list[dict] | None] = [None] * len(chunks)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=total, unit="run", desc="sweep")
    try:
        for future in as_completed(list(futures)):
            i = futures[future]
            results[i] = future.result()
            if bar is not None:
                bar.update(len(chunks[i]))
    finally:
        if bar is not None:
            bar.close()
    return results


def sweep(
    grid: Grid,
    metrics: list[str] | None = None,
    client: distributed.Client | str | concurrent.futures.Executor | None = None,
    fmu: str | os.PathLike[str] | None = None,
    scenario: Scenario | None = None,
    out: str | os.PathLike[str] | None = None,
    chunk_size: int | None = None,
    ship_fmu: bool = False,
    progress: bool = False,
) -> pd.DataFrame:
    """Runs every point of `grid` and returns one row per point: its values, the `metrics`
    (default all of `flexlink_piezo.METRICS`) and `error` ("" for a run that succeeded).

    `client`: a `distributed.Client`, a scheduler address ("tcp://host:8786"), an executor
    (`local_pool(n)`), or None for `local_pool` of one process per core, shut down at the
    end. A local run needs no scheduler: on a machine whose cores the workers fill, a
    LocalCluster's scheduler and client took 5–8 % of the sweep's CPU from them, a pool's
    feeder thread 1–2 % (python/benchmarks/sweep_bench.py). `ship_fmu` is moot on a pool.
    `fmu`: the plant FMU's path (default `default_fmu()`). Every worker must see a given (or
    $FLEXIBLE_LINK_PIEZO_FMU's, or a checkout's) file at the same path, unless `ship_fmu`
    uploads it to each worker (`Client.upload_file`); the default bundled FMU each worker
    takes from its own installed flexlink_piezo. Either way a worker whose file's SHA-256
    differs from the client's refuses the task, naming the client's flexlink_piezo version
    (and its own, for a bundled FMU). A point's keys are
    FMU parameter names or `SCENARIO_KEYS`; the rest of each run comes from `scenario`.
    `out`: a Parquet file to write the results to. `progress`: a tqdm bar on stderr.
    """
    wanted = list(METRICS if metrics is None else metrics)
    unknown = [m for m in wanted if m not in METRICS]
    if unknown:
        raise ValueError(f"unknown metrics {unknown}: choose from {METRICS}")
    scenario = scenario or Scenario()
    points = grid_points(grid)
    path, origin = (Path(fmu), None) if fmu is not None else locate(PLANT_FMU, FMU_VARIABLE)
    if not path.is_file():
        raise FileNotFoundError(missing_file_message(path, origin))
    _check_names(points, fmpy.read_model_description(str(path)))  # before any worker starts
    digest = file_digest(path)
    if ship_fmu:
        source = ("shipped", path.name)
    elif origin == "bundled":
        source = ("bundled", path.name)
    else:
        source = ("path", str(path.resolve()))
    records = points.to_dict("records")

    if client is None or isinstance(client, concurrent.futures.Executor):
        if source[0] == "shipped":
            source = ("path", str(path.resolve()))  # one machine: every process sees the file
        pool = local_pool(os.cpu_count() or 1) if client is None else client
        try:
            workers = getattr(pool, "_max_workers", None) or os.cpu_count() or 1
            chunks = _chunks(records, _chunk_size(len(records), workers, chunk_size))
            futures = {
                pool.submit(_run_chunk, source, digest, version(), chunk, scenario, wanted): i
                for i, chunk in enumerate(chunks)
            }
            results = _collect(futures, concurrent.futures.as_completed, chunks, progress,
                               len(records))
        finally:
            if client is None:
                pool.shutdown(cancel_futures=True)
    else:
        from distributed import Client, as_completed

        own_client = isinstance(client, str)
        if own_client:
            client = Client(client)
        try:
            if ship_fmu:
                client.upload_file(str(path), load=False)
            workers = max(1, len(client.scheduler_info().get("workers", {})))
            chunks = _chunks(records, _chunk_size(len(records), workers, chunk_size))
            futures = {
                client.submit(_run_chunk, source, digest, version(), chunk, scenario, wanted,
                              pure=False): i
                for i, chunk in enumerate(chunks)
            }
            results = _collect(futures, as_completed, chunks, progress, len(records))
        finally:
            if own_client:
                client.close()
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
