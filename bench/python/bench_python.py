"""Binding overhead of poise's Python module: per `check` call and per classified CG, against the same C++
calls timed inside the same process (poise._core._cpp_check_seconds / _cpp_classify_seconds run the library
loop in C++ with no Python in between). Medians of repetitions; machine and date printed.

Run: build/bench/python/bench_python   (or PYTHONPATH=build/python python3 bench/python/bench_python.py)
Options: --reps N (default 7); Google Benchmark's --benchmark_* options are accepted and ignored.
"""
import datetime
import os
import platform
import statistics
import sys
import time

import numpy as np

import poise
from poise import _core

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")


def median_time(f, reps):
    ts = []
    for _ in range(reps):
        t = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts)


def main(argv):
    reps = 7
    if "--reps" in argv:
        reps = int(argv[argv.index("--reps") + 1])
    print(f"# poise Python bindings overhead; {platform.node()} {platform.processor() or platform.machine()}, "
          f"{os.cpu_count()} cpus, python {platform.python_version()}, "
          f"{datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC; medians of {reps}")
    for name in ("stairs.json", "flat_feet.json", "v_groove.json"):
        path = os.path.join(ROOT, "examples", name)
        s = poise.read_scene(path)
        cg = ("1/2", "4/5") if name == "stairs.json" else ("0", "1/2")
        n = 200
        poise.check(s, cg)  # region cached
        cpp = median_time(lambda: _core._cpp_check_seconds(s._core, cg[0], cg[1], n), reps) / n
        py = median_time(lambda: [poise.check(s, cg) for _ in range(n)], reps) / n
        raw = median_time(lambda: [_core._cpp_check_seconds(s._core, cg[0], cg[1], 1) for _ in range(n)], reps) / n
        print(f"check    {name:16s} C++ {cpp * 1e6:9.2f} us/call   Python {py * 1e6:9.2f} us/call   "
              f"ratio {py / cpp:6.2f}   overhead {(py - cpp) * 1e6:8.2f} us/call "
              f"(crossing alone {(raw - cpp) * 1e6:6.2f} us)")
        cgs = np.random.default_rng(1).uniform(-1, 2, (1_000_000, 2))
        poise.classify(s, cgs[:10])  # analysis cached
        cpp = median_time(lambda: _core._cpp_classify_seconds(s._core, cgs), reps)
        py = median_time(lambda: poise.classify(s, cgs), reps)
        one = median_time(lambda: [poise.classify(s, cgs[:1]) for _ in range(1000)], reps) / 1000
        print(f"classify {name:16s} 1e6 CGs: C++ {cpp:6.3f} s   Python {py:6.3f} s   ratio {py / cpp:5.3f}   "
              f"overhead {(py - cpp) / len(cgs) * 1e9:6.1f} ns/CG; one-CG call {one * 1e6:6.2f} us")


if __name__ == "__main__":
    main(sys.argv[1:])
