"""The cores split among runs started side by side, as `slamsph sweep` splits them
(src/slamsph/study/sweep.cpp: threads = --threads if given, else max(1, cores / jobs)).

Without --threads a slamsph run takes every core, so N runs side by side would run N x cores
OpenMP threads; threads that outnumber the cores spin, and --jobs 2 on 2 cores measured 10x
slower. Every script that starts runs passes each one `--threads threads_per_run(...)`.
"""
import os


def available_cores():
    """The cores this process may run on (its affinity mask, as taskset or a container sets it),
    or os.cpu_count() where the platform has no affinity call."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


def threads_per_run(jobs, threads=0):
    """`threads` where given (> 0), else max(1, cores // jobs)."""
    return threads if threads > 0 else max(1, available_cores() // max(1, jobs))


def announce(script, jobs, threads, note=""):
    """Prints the split once, at the script's start."""
    print(f"{script}: {jobs} jobs x {threads} threads on {available_cores()} cores{note}",
          flush=True)
