"""Throughput of flexlink_piezo sweeps: a plain loop, dask.distributed workers and a local
process pool.

    python python/benchmarks/sweep_bench.py [--fmu PATH] [--runs 8] [--repeats 5]
        [--stop-time 30] [--chunk-size 1]

Each run is a 30 s closed loop (P control, a cycloidal 90° move in 0.5 s, 1 ms steps). The
configurations, each timed on the same sweep of `--runs` points:

- `loop`: one instance in this process, fmi2Reset between runs (`run_points`);
- `dask 1`, `dask 2`: a LocalCluster of 1 and of 2 single-threaded worker processes, as
  `sweep` started one before it ran local sweeps on a process pool;
- `pool 2`: `flexlink_piezo.sweep.local_pool(2)`, what `sweep` runs a local sweep on now.

They are interleaved: each repeat times every configuration once, back to back, so that a
change of the machine's load hits all of them alike, and each repeat's speed-up is the loop's
time over the configuration's in that repeat. Each repeat starts every cluster and pool afresh
and warms it by one untimed sweep (which unpacks the FMU in each process), and closes it after
its timed sweep: no idle cluster runs beside another configuration.

Wall-clock figures on a loaded machine measure the share of the cores this benchmark got as much
as its own cost, so it also prints CPU seconds per run: of this process for the loop, of this
process plus every worker process otherwise. The share of it spent in this process (the client
and the LocalCluster's scheduler, or the pool's feeder) is what competes with the workers for
the cores. The load average is printed beside the figures: a measurement, not a test.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import psutil

import flexlink_piezo as fl
from flexlink_piezo.sweep import local_cluster, local_pool, run_points


def load() -> str:
    """The 1-, 5- and 15-minute load averages."""
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def cpu(procs: list[psutil.Process]) -> float:
    """User and system CPU seconds of `procs` so far."""
    return sum(sum(p.cpu_times()[:2]) for p in procs)


def main() -> None:
    """Runs the benchmark and prints its figures."""
    from distributed import Client

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu", default=None, help="the plant FMU (default as flexlink_piezo.run)")
    ap.add_argument("--runs", type=int, default=8, help="points per timed sweep")
    ap.add_argument("--repeats", type=int, default=5, help="timed sweeps per configuration")
    ap.add_argument("--stop-time", type=float, default=30.0, help="length of each run [s]")
    ap.add_argument("--chunk-size", type=int, default=1, help="points per task (not the loop)")
    args = ap.parse_args()

    scenario = fl.Scenario(stop_time=args.stop_time, move_duration=0.5)
    grid = {"Kp": [200.0 * (i + 1) for i in range(args.runs)]}
    points = fl.grid_points(grid).to_dict("records")
    print(f"{args.runs} runs of {args.stop_time:g} s (P control, 1 ms steps) per sweep, "
          f"{args.repeats} repeats, {args.chunk_size} point(s) per task; {os.cpu_count()} "
          f"cores; load before: {load()}")

    plant = fl.Plant(args.fmu)
    me = psutil.Process()

    def loop() -> None:
        run_points(plant, points, scenario, fl.METRICS)

    def dask(workers: int):
        cluster = local_cluster(workers)
        client = Client(cluster)

        def run() -> None:
            fl.sweep(grid, client=client, fmu=plant.path, scenario=scenario,
                     chunk_size=args.chunk_size)

        def close() -> None:
            client.close()
            cluster.close()

        return run, lambda: [psutil.Process(p) for p in client.run(os.getpid).values()], close

    def pool(workers: int):
        executor = local_pool(workers)

        def run() -> None:
            fl.sweep(grid, client=executor, fmu=plant.path, scenario=scenario,
                     chunk_size=args.chunk_size)

        return run, lambda: [psutil.Process(p) for p in executor._processes], executor.shutdown

    # Each configuration starts (None: nothing to start) into (run one sweep, the processes
    # whose CPU it spends besides this one, close).
    configs = {"loop": None, "dask 1": lambda: dask(1), "dask 2": lambda: dask(2),
               "pool 2": lambda: pool(2)}
    loop()  # untimed: the library loaded, caches filled
    wall = {name: [] for name in configs}
    cpus = {name: [] for name in configs}
    shares = {name: [] for name in configs}
    started = {name: [] for name in configs}
    for _ in range(args.repeats):
        for name, start in configs.items():
            # Started afresh in every repeat, so that no idle cluster's heartbeats run beside
            # another configuration's sweep.
            run, procs, close = (loop, lambda: [], lambda: None) if start is None else start()
            t0 = time.perf_counter()
            run()  # untimed but for start-up: unpacks the FMU in each process, imports all
            started[name].append(time.perf_counter() - t0)
            others = procs()
            t0, own0, theirs0 = time.perf_counter(), cpu([me]), cpu(others)
            run()
            wall[name].append(time.perf_counter() - t0)
            own, theirs = cpu([me]) - own0, cpu(others) - theirs0
            close()
            cpus[name].append((own + theirs) / args.runs)
            shares[name].append(own / (own + theirs))
    plant.close()
    print(f"load after: {load()}")

    def fmt(xs, unit=""):
        return "[" + ", ".join(f"{x:.2f}{unit}" for x in xs) + "]"

    loop_cpu = statistics.median(cpus["loop"])
    for name in configs:
        rate = args.runs / statistics.median(wall[name])
        line = (f"{name:>6}: {rate:6.2f} runs/s (sweeps {fmt(wall[name], ' s')}), "
                f"{statistics.median(cpus[name]):.3f} CPU s/run")
        if name != "loop":
            ratios = [a / b for a, b in zip(wall["loop"], wall[name])]
            line += (f" ({(statistics.median(cpus[name]) / loop_cpu - 1) * 100:+.1f} % of the "
                     f"loop's), this process {statistics.median(shares[name]) * 100:.1f} % of it;"
                     f" speed-up per repeat {fmt(ratios, 'x')}, median "
                     f"{statistics.median(ratios):.2f}x; start-up and first sweep "
                     f"{statistics.median(started[name]):.1f} s")
        print(line)


if __name__ == "__main__":
    main()
