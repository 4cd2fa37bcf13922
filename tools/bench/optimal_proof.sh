#!/usr/bin/env bash
# Optimal engines on the conditional articulated model: for each engine and size, how many random instances it
# proves optimal (plan length = the generator's closed-form optimum, plan accepted by `plan-solve validate`), and
# its times (plan-solve's own totals: parsing, grounding and search). Runs tools/bench/articulated_grid.sh and
# summarises its lines; one table row per (engine, joints).
#
#   tools/bench/optimal_proof.sh BUILD_DIR "ENGINE:JOINTS... ..." GRANULARITY SEEDS TIME_LIMIT [INIT]
#   e.g. tools/bench/optimal_proof.sh build "astar-scp:5,10,15,20 bfs:3,4,5 astar:5" 30 5 60
set -euo pipefail
build=$1 runs=$2 granularity=$3 seeds=$4 limit=$5 init=${6:-straight}
here=$(cd "$(dirname "$0")" && pwd)
printf 'engine\tjoints\tinstances\tsolved\toptimal\tvalid\tmean_total_s\tmax_total_s\tmean_search_s\tmax_expanded\n'
for run in $runs; do
  engine=${run%%:*}
  for joints in ${run#*:}; do
    joints=${joints//,/ }
    for j in $joints; do
      "$here/articulated_grid.sh" "$build" conditional "$j" "$granularity" "$seeds" "$limit" "$engine" "$init" |
        awk -F'\t' -v engine="$engine" -v j="$j" '
          { n++; if ($5 == "solved") { solved++; if ($12 == $13) opt++; if ($14 == "yes") valid++ }
            total += $8; if ($8 > max_total) max_total = $8; search += $10; if ($11 > max_exp) max_exp = $11 }
          END { printf "%s\t%s\t%d\t%d\t%d\t%d\t%.3f\t%.3f\t%.3f\t%d\n", engine, j, n, solved, opt, valid,
                       total / n, max_total, search / n, max_exp }'
    done
  done
done
