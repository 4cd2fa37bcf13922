#!/usr/bin/env bash
# Plan quality and time of one engine on the encodings where either side of a joint turns (authors, two-sided),
# against breadth-first search (where it finishes) and the optimum of tools/bench/upstream_optimum.py. Every
# plan goes through `plan-solve validate`. One tab-separated line per problem:
#   model joints granularity init seed status length search_s total_s cpu_s optimum bfs_length bfs_search_s valid
# cpu_s is the user + system time of the whole plan-solve process (parse, ground, search), which the machine's
# load inflates less than the wall-clock figures; bfs_length is "-" where BFS is not run.
#
#   tools/bench/agenda_quality.sh BUILD_DIR MODEL "JOINTS..." GRANULARITY SEEDS TIME_LIMIT [ENGINE] [INIT] [BFS_MAX_JOINTS]
#   e.g. tools/bench/agenda_quality.sh build authors "3 4 5 6 10" 45 10 30 agenda random 6
set -euo pipefail
build=$1 model=$2 sizes=$3 gran=$4 seeds=$5 limit=$6 engine=${7:-agenda} init=${8:-random} bfs_max=${9:-6}
here=$(cd "$(dirname "$0")/../.." && pwd)
ps=$build/tools/plan-solve
domain=$here/domains/articulated/$model-domain.pddl
[ "$model" = authors ] && domain=$here/domains/articulated/authors-conditional-domain.pddl
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for j in $sizes; do
  for s in $(seq 1 "$seeds"); do
    p=$work/p.pddl
    "$ps" generate --model "$model" --joints "$j" --granularity "$gran" --seed "$s" --init "$init" -o "$p"
    optimum=$(python3 "$here/tools/bench/upstream_optimum.py" "$model" "$p")
    /usr/bin/time -f "%U %S" -o "$work/cpu" "$ps" solve --json --engine "$engine" --time-limit "$limit" "$domain" "$p" \
      > "$work/out.json" || true
    cpu=$(awk '{printf "%.3f", $1 + $2}' "$work/cpu")
    status=$(jq -r .status "$work/out.json" 2>/dev/null || echo error)
    valid=-
    if [ "$status" = solved ]; then
      jq -r '.plan[]' "$work/out.json" > "$work/plan"
      if "$ps" validate "$domain" "$p" "$work/plan" > /dev/null 2>&1; then valid=yes; else valid=no; fi
    fi
    bfs_length=- bfs_search=-
    if [ "$j" -le "$bfs_max" ]; then
      "$ps" solve --json --engine bfs --time-limit "$limit" "$domain" "$p" > "$work/bfs.json" || true
      if [ "$(jq -r .status "$work/bfs.json")" = solved ]; then
        bfs_length=$(jq -r .plan_length "$work/bfs.json")
        bfs_search=$(jq -r '.statistics.search_seconds * 1000 | round / 1000' "$work/bfs.json")
      fi
    fi
    jq -r --arg m "$model" --arg j "$j" --arg g "$gran" --arg i "$init" --arg s "$s" --arg c "$cpu" \
      --arg o "$optimum" --arg bl "$bfs_length" --arg bs "$bfs_search" --arg v "$valid" \
      '[$m, $j, $g, $i, $s, .status, (.plan_length // 0 | tostring),
        (.statistics.search_seconds * 1000 | round / 1000 | tostring),
        (.statistics.total_seconds * 1000 | round / 1000 | tostring), $c, $o, $bl, $bs, $v] | join("\t")' \
      "$work/out.json"
  done
done
