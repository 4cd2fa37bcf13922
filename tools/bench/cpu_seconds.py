#!/usr/bin/env python3
"""CPU seconds (user + system) of a command, the least over REPEATS runs, to the microsecond: on a loaded machine
the CPU time of a short run is a steadier figure than its wall-clock time.

    cpu_seconds.py REPEATS COMMAND [ARG...]"""
import resource
import subprocess
import sys

repeats, command = int(sys.argv[1]), sys.argv[2:]
best = None
for _ in range(repeats):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    used = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    best = used if best is None else min(best, used)
print(f"{best:.4f}")
