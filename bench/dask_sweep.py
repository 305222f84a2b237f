#!/usr/bin/env python3
"""adrc.sweep through Dask (issue 13): scaling from 1 to 2 workers, overhead.

Run from the repo after building (not a test; needs python3-distributed):
    PYTHONPATH=build/release/python /usr/bin/python3 bench/dask_sweep.py

The 1,000-point sweep of bench/sweep_setup.hpp (bench_sweep's BM_sweep): the
case study with the bandwidth-parametrized observer, Dormand-Prince at rtol
1e-8, T = 10 s, metrics on a 1e-2 grid; Gamma_22 = 0..100 (25) x omega_o =
100..1000 (40, log), case diag(1,10), d = 2 sin t. Four variants, run round
robin --repeat times (medians):
  in-process jobs=1, jobs=2     adrc.sweep in this process (C++ threads)
  dask 1 worker, 2 workers      adrc.sweep(..., executor=Client) on a
                                LocalCluster of single-threaded worker
                                processes, chunked (--chunk-size)
It prints the wall time and the CPU seconds (this process, with the
scheduler, plus the workers), the scaling (dask 1 worker / dask 2 workers;
goal >= 1.8) and the overhead (dask 2 workers against in-process jobs=2;
goal <= 10%). Every table is checked byte for byte against the in-process
one. The clusters' start and a warm-up sweep (the workers' import of adrc)
are not timed. Wall times need an otherwise idle machine (the load average
is printed); the CPU seconds are less sensitive to other work. --quiet-dask
turns down Dask's background work (QUIET below), which on 2 cores competes
with the sweep.
"""

import argparse
import contextlib
import os
import re
import statistics
import sys
import time

import adrc

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
VARY = {"compensator.Gamma[diag(1,10)].value[1][1]": "0..100:25", "observer.bandwidth": "100..1000:40:log"}
OPTIONS = {"case": "diag(1,10)", "disturbance": "sin", "source": "bench.toml"}
# Idle, Dask's defaults cost about 17% of one core on a 2-worker LocalCluster
# (the workers' statistical profiler every 10 ms, the event loops' 20 ms
# ticks, the monitors); these bring it to about 3%.
QUIET = {"distributed.worker.profile.enabled": False, "distributed.admin.tick.interval": "1s",
         "distributed.admin.system-monitor.interval": "2s", "distributed.worker.memory.monitor-interval": "1s"}


def scenario():
    """bench/sweep_setup.hpp's sweep_scenario()."""
    with open(os.path.join(REPO, "scenarios", "paper_case_study.toml")) as f:
        t = f.read()
    for a, b in (('integrator = "rk4"', 'integrator = "dopri5"\nrtol = 1e-8'),
                 ("poles = [-400.0, -400.0, -400.0]", "bandwidth = 400.0"),
                 ("record_every = 10", "record_every = 0"),
                 ("h = 1e-4", "h = 1e-2")):  # io::set_numeric(t, {{"simulation.h", 1e-2}})
        # the key's line, not a comment that quotes it
        t, n = re.subn(rf"^{re.escape(a)}(?=\s|$)", lambda m: b, t, count=1, flags=re.M)
        if n != 1:
            sys.exit(f"dask_sweep: the case study changed: no line {a}")
    return t


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("-r", "--repeat", type=int, default=5)
    p.add_argument("--chunk-size", type=int, default=None,
                   help="points per task (default: adrc's, about 8 tasks per worker)")
    p.add_argument("--quiet-dask", action="store_true",
                   help="Dask's background work turned down: " + ", ".join(f"{k} = {v}" for k, v in QUIET.items()))
    a = p.parse_args()
    import dask
    import distributed

    if a.quiet_dask:
        dask.config.set(QUIET)

    text = scenario()
    ref = adrc.sweep(text, VARY, jobs=2, **OPTIONS)
    if len(ref) != 1000 or not ref.ok().all():
        sys.exit("dask_sweep: the sweep has failed rows")
    ref = ref.to_json()
    with contextlib.ExitStack() as stack:
        clients = {}
        for workers in (1, 2):
            cluster = stack.enter_context(distributed.LocalCluster(
                n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0"))
            clients[workers] = stack.enter_context(distributed.Client(cluster))
            adrc.sweep(text, {"observer.bandwidth": [100, 200, 300, 400]}, executor=clients[workers],
                       **OPTIONS)  # warm up: the workers import adrc

        def in_process(jobs):
            return lambda: adrc.sweep(text, VARY, jobs=jobs, **OPTIONS), lambda: 0.0

        def dask(workers):
            c = clients[workers]
            cpu = lambda: sum(c.run(time.process_time).values())  # noqa: E731 - the workers' CPU seconds
            return lambda: adrc.sweep(text, VARY, executor=c, chunk_size=a.chunk_size, **OPTIONS), cpu

        runs = {"in-process jobs=1": in_process(1), "in-process jobs=2": in_process(2),
                "dask 1 worker": dask(1), "dask 2 workers": dask(2)}
        wall = {k: [] for k in runs}
        cpu = {k: [] for k in runs}
        for _ in range(a.repeat):  # round robin: a change of the machine's load hits every variant alike
            for name, (fn, other_cpu) in runs.items():
                c0, o0, t0 = time.process_time(), other_cpu(), time.perf_counter()
                t = fn()
                wall[name].append(time.perf_counter() - t0)
                cpu[name].append(time.process_time() - c0 + other_cpu() - o0)
                if t.to_json() != ref:
                    sys.exit(f"dask_sweep: {name}: the table differs from the in-process one")
    med = {k: statistics.median(v) for k, v in wall.items()}
    print(f"{'':<20} {'wall [s]':>9} {'CPU [s]':>9}   wall of each run [s]")
    for k in runs:
        print(f"{k:<20} {med[k]:9.3f} {statistics.median(cpu[k]):9.3f}   {', '.join(f'{t:.3f}' for t in wall[k])}")
    cpu_med = {k: statistics.median(v) for k, v in cpu.items()}
    over = lambda d, x, y: f"{100 * (d[x] / d[y] - 1):+.1f}%"  # noqa: E731
    print(f"in-process scaling (jobs=1 / jobs=2):      {med['in-process jobs=1'] / med['in-process jobs=2']:.2f}x")
    print(f"dask scaling (1 worker / 2 workers):       {med['dask 1 worker'] / med['dask 2 workers']:.2f}x"
          "  (goal >= 1.8)")
    print(f"dask overhead, wall (2 workers vs jobs=2): {over(med, 'dask 2 workers', 'in-process jobs=2')}"
          "  (goal <= 10%)")
    print(f"dask overhead, wall (1 worker vs jobs=1):  {over(med, 'dask 1 worker', 'in-process jobs=1')}")
    print(f"dask overhead, CPU (2 workers vs jobs=2):  {over(cpu_med, 'dask 2 workers', 'in-process jobs=2')}"
          "  (driver, scheduler and workers against the threads)")
    print(f"load average (1, 5, 15 min) at the end: {', '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
