#!/usr/bin/env python3
"""Optimal plan length of a generated problem in the authors' or the two-sided encoding (a benchmark reference,
not used by the planner; checked against breadth-first search by tools/bench/agenda_quality.sh).

Both encodings turn one side of a joint: the downstream side of joint j turns the orientations of links j..n,
the upstream side of joint j turns links 1..j (authors: the pivot's own orientation included, and never for
joint 1, whose upstream link is the fixed ground) or links 1..j-1 (two-sided: the hidden frame link is fixed).
With d_k the number of steps link k must turn (mod m) and D_k = d_k - d_(k-1) (d_0 = d_(n+1) = 0), a downstream
turn of joint j moves one unit between D_j and D_(n+1), an upstream turn between D_1 and D_(j+1) (authors) or D_j
(two-sided). The optimum is the cheapest way of routing each D_k to one of the two ends, a small dynamic programme
over the running sum mod m.

    upstream_optimum.py MODEL PROBLEM.pddl...      MODEL: authors or two-sided"""
import re
import sys


def ring(x, m):
    x %= m
    return min(x, m - x)


def optimum(model, initial, goal, m):
    n = len(initial)
    d = [0] + [(g - i) % m for i, g in zip(initial, goal)] + [0]
    D = [None] + [d[k] - d[k - 1] for k in range(1, n + 2)]
    # nodes that an upstream turn can serve (besides node 1): authors j+1 for j = 2..n-1, two-sided j for 2..n
    choice = range(3, n + 1) if model == "authors" else range(2, n + 1)
    fixed = [k for k in range(2, n + 1) if k not in choice]
    best = {0: 0}  # running sum of upstream turns mod m -> cost
    for k in choice:
        nxt = {}
        for s, c in best.items():
            for b in range(-(m // 2), m // 2 + 1):
                v, t = c + abs(b) + ring(D[k] + b, m), (s + b) % m
                if v < nxt.get(t, 1 << 30):
                    nxt[t] = v
        best = nxt
    return sum(ring(D[k], m) for k in fixed) + min(c + ring(D[1] - s, m) for s, c in best.items())


def from_file(model, path):
    text = open(path).read()
    gran = int(re.search(r"joints at (\d+) deg", text).group(1))
    read = lambda what: [int(x) // gran for x in
                         re.search(what + r" orientations \(deg, l1..ln\): ([0-9 ]+)", text).group(1).split()]
    return optimum(model, read("initial"), read("goal"), 360 // gran)


if __name__ == "__main__":
    for p in sys.argv[2:]:
        print(from_file(sys.argv[1], p))
