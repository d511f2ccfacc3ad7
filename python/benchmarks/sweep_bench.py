"""Throughput of flexlink_piezo sweeps: a plain loop against dask.distributed workers.

    python python/benchmarks/sweep_bench.py [--fmu PATH] [--runs 8] [--repeats 3] [--stop-time 30]
        [--chunk-size 1]

Each run is a 30 s closed loop (P control, a cycloidal 90° move in 0.5 s, 1 ms steps). Prints,
as medians over the repeats: runs per second of the plain loop (one instance in this process,
fmi2Reset between runs), of a LocalCluster of 1 and of 2 single-threaded worker processes, the
2-worker speed-up over the loop, and the Dask path's per-run overhead (1 worker against the
loop, cluster start-up excluded and reported apart). Not a test: the figures depend on the
machine and on what else runs on it, so the load average is printed beside them.

Wall-clock figures on a loaded machine measure the share of the cores this benchmark got as much
as its own cost, so it also prints CPU seconds per run: of this process for the loop, of this
process (client and scheduler) plus every worker process for the Dask path. Their ratio is the
Dask path's overhead in work done, which other processes' load does not change. The share of
the Dask path's CPU spent in this process, the client and the LocalCluster's scheduler, is what
competes with the workers for the cores.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import psutil

import flexlink_piezo as fl
from flexlink_piezo.sweep import local_cluster, run_points


def load() -> str:
    """The 1-, 5- and 15-minute load averages."""
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def main() -> None:
    """Runs the benchmark and prints its figures."""
    from distributed import Client

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu", default=None, help="the plant FMU (default as flexlink_piezo.run)")
    ap.add_argument("--runs", type=int, default=8, help="points per timed sweep")
    ap.add_argument("--repeats", type=int, default=3, help="timed sweeps per configuration")
    ap.add_argument("--stop-time", type=float, default=30.0, help="length of each run [s]")
    ap.add_argument("--chunk-size", type=int, default=1, help="points per Dask task")
    args = ap.parse_args()

    scenario = fl.Scenario(stop_time=args.stop_time, move_duration=0.5)
    grid = {"Kp": [200.0 * (i + 1) for i in range(args.runs)]}
    points = fl.grid_points(grid).to_dict("records")
    print(f"{args.runs} runs of {args.stop_time:g} s (P control, 1 ms steps) per sweep, "
          f"{args.repeats} repeats; {os.cpu_count()} cores; load before: {load()}")

    plant = fl.Plant(args.fmu)
    run_points(plant, points[:1], scenario, fl.METRICS)  # warm: library loaded, caches filled
    loop, loop_cpu = [], []
    for _ in range(args.repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        run_points(plant, points, scenario, fl.METRICS)
        loop.append(time.perf_counter() - t0)
        loop_cpu.append(time.process_time() - c0)
    plant.close()

    timings = {}
    for workers in (1, 2):
        t0 = time.perf_counter()
        cluster = local_cluster(workers)  # as `sweep` starts one
        client = Client(cluster)
        started = time.perf_counter() - t0
        # A first sweep unpacks the FMU on each worker and imports everything: not timed.
        fl.sweep(grid, client=client, fmu=plant.path, scenario=scenario, chunk_size=1)
        procs = [psutil.Process(pid) for pid in client.run(os.getpid).values()]

        def workers_cpu():
            return sum(sum(p.cpu_times()[:2]) for p in procs)

        times, cpus, shares = [], [], []
        for _ in range(args.repeats):
            t0, own0, w0 = time.perf_counter(), time.process_time(), workers_cpu()
            # One point per task by default: both workers busy to the end, the most per-task
            # overhead.
            fl.sweep(
                grid, client=client, fmu=plant.path, scenario=scenario, chunk_size=args.chunk_size
            )
            times.append(time.perf_counter() - t0)
            # This process is the client and the LocalCluster's scheduler.
            own, theirs = time.process_time() - own0, workers_cpu() - w0
            cpus.append(own + theirs)
            shares.append(own / (own + theirs))
        client.close()
        cluster.close()
        timings[workers] = (times, started, cpus, shares)

    def rate(times):
        return args.runs / statistics.median(times)

    def fmt(xs):
        return "[" + ", ".join(f"{x:.2f}" for x in xs) + "]"

    def per_run(cpus):
        return statistics.median(cpus) / args.runs

    print(f"plain loop:          {rate(loop):6.3f} runs/s  (median of {fmt(loop)} s), "
          f"{per_run(loop_cpu):.3f} CPU s/run")
    for w, (times, started, cpus, shares) in timings.items():
        print(f"dask, {w} worker(s):   {rate(times):6.3f} runs/s  (median of {fmt(times)} s), "
              f"{per_run(cpus):.3f} CPU s/run; cluster start {started:.1f} s; client and "
              f"scheduler {statistics.median(shares) * 100:.1f} % of that CPU")
    speedup = rate(timings[2][0]) / rate(loop)
    overhead = statistics.median(timings[1][0]) / statistics.median(loop) - 1.0
    print(f"speed-up, 2 workers over the plain loop: {speedup:.2f}x (target >= 1.7)")
    print(f"Dask per-run overhead, 1 worker against the loop: {overhead * 100:+.1f} % wall "
          f"(target <= 10 %), {(per_run(timings[1][2]) / per_run(loop_cpu) - 1) * 100:+.1f} % CPU "
          f"(1 worker), {(per_run(timings[2][2]) / per_run(loop_cpu) - 1) * 100:+.1f} % CPU "
          f"(2 workers)")
    print(f"load after: {load()}")


if __name__ == "__main__":
    main()
