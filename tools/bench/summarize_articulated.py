#!/usr/bin/env python3
"""Markdown table from tools/bench/articulated_grid.sh output (stdin): one row per (model, joints, granularity).

time = total_seconds of plan-solve (parse + ground + search, without process start), median / max over seeds;
expanded: median; length / optimum: sum over the seeds of the plan lengths and of the optima; worst: the largest
single ratio. A run that is not solved with a valid plan counts as unsolved."""
import statistics
import sys
from collections import OrderedDict

cells = OrderedDict()
for line in sys.stdin:
    f = line.rstrip("\n").split("\t")
    if len(f) != 14:
        continue  # uptime lines
    model, joints, gran, seed, status, engine, wall, total, ground, search, expanded, length, optimum, valid = f
    cells.setdefault((model, int(joints), int(gran)), []).append(
        dict(solved=status == "solved" and valid == "yes", engine=engine, total=float(total),
             ground=float(ground), expanded=int(expanded), length=int(length), optimum=int(optimum)))

print("| model | joints | δ | solved | engines | time median (s) | time max (s) | grounding max (s) | expanded median "
      "| plan length / optimum | worst seed |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
ratios = []
for (model, joints, gran), runs in cells.items():
    ok = [r for r in runs if r["solved"]]
    times = [r["total"] for r in runs]
    lengths = sum(r["length"] for r in ok)
    optima = sum(r["optimum"] for r in ok)
    worst = max((r["length"] / r["optimum"] for r in ok if r["optimum"] > 0), default=1.0)
    ratios.extend(r["length"] / r["optimum"] for r in ok if r["optimum"] > 0)
    engines = ",".join(sorted({r["engine"] for r in ok}))
    print(f"| {model} | {joints} | {gran}° | {len(ok)}/{len(runs)} | {engines} | {statistics.median(times):.3f} | "
          f"{max(times):.3f} | {max(r['ground'] for r in runs):.3f} | "
          f"{statistics.median(r['expanded'] for r in runs):.0f} | {lengths} / {optima} = {lengths / max(optima, 1):.3f} | "
          f"{worst:.3f} |")
if ratios:
    print(f"\nMean of the per-instance ratios plan length / optimum: {statistics.mean(ratios):.3f} "
          f"({len(ratios)} instances, worst {max(ratios):.3f}).")
