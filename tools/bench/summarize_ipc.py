#!/usr/bin/env python3
"""Markdown table from tools/bench/ipc_sweep.sh: one row per domain.

  summarize_ipc.py SWEEP.tsv GROUND.tsv

SWEEP.tsv: domain problem limit status engine wall total grounding expanded length valid message
GROUND.tsv (ipc_sweep.sh --ground): domain grounded/total slowest_wall largest error"""
import statistics
import sys
from collections import OrderedDict

runs = OrderedDict()
for line in open(sys.argv[1]):
    f = line.rstrip("\n").split("\t")
    if len(f) < 11:
        continue
    runs.setdefault(f[0], []).append(f)
ground = {}
for line in open(sys.argv[2]):
    f = line.rstrip("\n").split("\t")
    if len(f) >= 2:
        ground[f[0]] = (f[1], f[4] if len(f) > 4 else "")

print("| domain | grounds (first 5) | solved | limit (s) | time of solved: median / max (s) | grounding max (s) "
      "| engines | not solved |")
print("|---|---|---|---|---|---|---|---|")
total_solved = total = 0
for domain, rows in runs.items():
    solved = [r for r in rows if r[3] == "solved" and r[10] == "yes"]
    invalid = [r for r in rows if r[3] == "solved" and r[10] != "yes"]
    total_solved += len(solved)
    total += len(rows)
    times = [float(r[6]) for r in solved]
    limits = sorted({r[2] for r in rows}, key=float, reverse=True)
    grounding = [float(r[7]) for r in rows if r[7] not in ("-", "")]
    others = {}
    for r in rows:
        if r in solved:
            continue
        key = r[3] + (" (invalid plan)" if r in invalid else "")
        others[key] = others.get(key, 0) + 1
    g = ground.get(domain, ("?", ""))
    engines = ",".join(sorted({r[4] for r in solved}))
    time_text = f"{statistics.median(times):.2f} / {max(times):.2f}" if times else "–"
    ground_text = g[0] + ("" if not g[1] else f": {g[1]}")
    print(f"| {domain} | {ground_text} | {len(solved)}/{len(rows)} | {' then '.join(limits)} | {time_text} | "
          f"{max(grounding) if grounding else 0:.2f} | {engines or '–'} | "
          f"{', '.join(f'{v}× {k}' for k, v in others.items()) or '–'} |")
print(f"\nTotal: {total_solved}/{total} solved with a valid plan.")
