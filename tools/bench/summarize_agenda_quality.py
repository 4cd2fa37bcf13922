#!/usr/bin/env python3
"""Markdown table from tools/bench/agenda_quality.sh output (stdin): one row per (model, joints, δ, initial shape).
Sums over the seeds of the plan lengths, of the optima and of BFS's lengths; how many plans are longer than the
optimum; the largest search, total (parse + ground + search) and process CPU times."""
import sys
from collections import OrderedDict

cells = OrderedDict()
for line in sys.stdin:
    f = line.rstrip("\n").split("\t")
    if len(f) != 14:
        continue
    model, joints, gran, init, seed, status, length, search, total, cpu, optimum, bfs, bfs_search, valid = f
    cells.setdefault((model, int(joints), int(gran), init), []).append(dict(
        ok=status == "solved" and valid == "yes", length=int(length), search=float(search), total=float(total),
        cpu=float(cpu), optimum=int(optimum), bfs=None if bfs == "-" else int(bfs),
        bfs_search=None if bfs_search == "-" else float(bfs_search)))

print("| model | links | δ | initial | solved, valid | plan length (sum) | optimum (sum) | BFS (sum) | longer than "
      "the optimum | search max (s) | total max (s) | CPU max (s) | BFS search max (s) |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for (model, joints, gran, init), runs in cells.items():
    ok = [r for r in runs if r["ok"]]
    bfs = [r["bfs"] for r in runs if r["bfs"] is not None]
    bfs_sum = str(sum(bfs)) if len(bfs) == len(runs) else (f"{sum(bfs)} ({len(bfs)} solved)" if bfs else "–")
    bfs_time = [r["bfs_search"] for r in runs if r["bfs_search"] is not None]
    longer = sum(1 for r in ok if r["length"] > r["optimum"])
    print(f"| {model} | {joints} | {gran}° | {init} | {len(ok)}/{len(runs)} | {sum(r['length'] for r in ok)} | "
          f"{sum(r['optimum'] for r in ok)} | {bfs_sum} | {longer} | {max(r['search'] for r in runs):.3f} | "
          f"{max(r['total'] for r in runs):.3f} | {max(r['cpu'] for r in runs):.3f} | "
          f"{max(bfs_time):.3f} |" if bfs_time else
          f"| {model} | {joints} | {gran}° | {init} | {len(ok)}/{len(runs)} | {sum(r['length'] for r in ok)} | "
          f"{sum(r['optimum'] for r in ok)} | {bfs_sum} | {longer} | {max(r['search'] for r in runs):.3f} | "
          f"{max(r['total'] for r in runs):.3f} | {max(r['cpu'] for r in runs):.3f} | – |")
