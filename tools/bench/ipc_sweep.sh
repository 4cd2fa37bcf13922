#!/usr/bin/env bash
# IPC sweep through the command line: for each domain folder, the first N problems in natural order (p2 before
# p10), `plan-solve solve --json` under the time limit (parsing and grounding included), every plan checked with
# `plan-solve validate`. A domain whose first two problems both hit the time limit gets the lower limit
# LOW_LIMIT for the rest (the problems grow in size). One tab-separated line per run:
#   domain problem limit status engine wall_s total_s grounding_s expanded length valid message
#
#   tools/bench/ipc_sweep.sh BUILD_DIR IPC_DIR N TIME_LIMIT LOW_LIMIT [DOMAIN...]
#     SOLVE_OPTIONS="--engine lama --landmark-preferred false" adds options to every solve (default: auto)
#   tools/bench/ipc_sweep.sh --ground BUILD_DIR IPC_DIR N      # parse + ground the first N problems of every domain
#     (one line per domain: how many grounded, the largest task's size, the first error verbatim)
set -uo pipefail
domain_for() {  # domain.pddl, or a per-problem domain (pNN-domain.pddl / domain_pNN.pddl)
  local dir=$1 stem=$2
  if [ -f "$dir/$stem-domain.pddl" ]; then echo "$dir/$stem-domain.pddl"
  elif [ -f "$dir/${stem%%-*}-domain.pddl" ]; then echo "$dir/${stem%%-*}-domain.pddl"  # psr-small: p01-s2-...
  elif [ -f "$dir/domain_$stem.pddl" ]; then echo "$dir/domain_$stem.pddl"
  else echo "$dir/domain.pddl"; fi
}
problems() { ls "$1" | grep '\.pddl$' | grep -v domain | sort -V; }
if [ "$1" = --ground ]; then
  ps=$2/tools/plan-solve
  for dir in "$3"/*/; do
    dir=${dir%/}
    ok=0 total=0 error="" slowest=0 summary=""
    for problem in $(problems "$dir" | head -"$4"); do
      total=$((total + 1))
      start=$(date +%s.%N)
      out=$(timeout "${GROUND_TIMEOUT:-300}" "$ps" ground "$(domain_for "$dir" "${problem%.pddl}")" "$dir/$problem" 2>&1)
      rc=$?
      wall=$(echo "$(date +%s.%N) - $start" | bc)
      if [ $rc = 0 ]; then
        ok=$((ok + 1))
        if [ "$(echo "$wall > $slowest" | bc)" = 1 ]; then
          slowest=$wall
          summary="$problem: $(echo "$out" | grep -E '^(operators|conditional effects|axioms):' | sed 's/ (.*//' | tr '\n' ';')"
        fi
      elif [ -z "$error" ]; then
        error="$problem: exit $rc: $(echo "$out" | head -2 | tr '\n\t' '  ')"
      fi
    done
    printf '%s\t%s/%s\t%.2f\t%s\t%s\n' "$(basename "$dir")" "$ok" "$total" "$slowest" "$summary" "$error"
  done
  exit 0
fi
build=$1 ipc=$2 n=$3 limit=$4 low=$5
shift 5
ps=$build/tools/plan-solve
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [ $# -gt 0 ]; then dirs=("$@"); else dirs=("$ipc"/*/); fi
for dir in "${dirs[@]}"; do
  case $dir in /*) ;; *) [ -d "$dir" ] || dir=$ipc/$dir ;; esac  # a domain name, or a path as given
  dir=${dir%/}
  name=$(basename "$dir")
  timeouts=0 k=0
  for problem in $(problems "$dir" | head -"$n"); do
    k=$((k + 1))
    this_limit=$limit
    if [ $k -gt 2 ] && [ $timeouts -ge 2 ]; then this_limit=$low; fi
    stem=${problem%.pddl}
    domain=$(domain_for "$dir" "$stem")
    start=$(date +%s.%N)
    "$ps" solve --json --time-limit "$this_limit" --memory-limit 3072 ${SOLVE_OPTIONS:-} "$domain" "$dir/$problem" > "$work/out.json" 2> "$work/err"
    rc=$?
    wall=$(echo "$(date +%s.%N) - $start" | bc)
    if ! jq -e . "$work/out.json" > /dev/null 2>&1; then
      printf '%s\t%s\t%s\texit %s\t-\t%.2f\t-\t-\t-\t-\t-\t%s\n' "$name" "$problem" "$this_limit" "$rc" "$wall" \
        "$(head -2 "$work/err" "$work/out.json" | tr '\n\t' '  ' | cut -c1-200)"
      continue
    fi
    status=$(jq -r .status "$work/out.json")
    [ "$status" = "time limit" ] && timeouts=$((timeouts + 1))
    valid=-
    if [ "$status" = solved ]; then
      jq -r '.plan[]' "$work/out.json" > "$work/plan"
      if "$ps" validate "$domain" "$dir/$problem" "$work/plan" > /dev/null 2>&1; then valid=yes; else valid=no; fi
    fi
    jq -r --arg d "$name" --arg p "$problem" --arg l "$this_limit" --arg w "$wall" --arg v "$valid" \
      '[$d, $p, $l, .status, .engine, ($w | tonumber * 100 | round / 100 | tostring),
        (.statistics.total_seconds * 100 | round / 100 | tostring),
        (.statistics.grounding_seconds * 100 | round / 100 | tostring),
        (.statistics.expanded | tostring), (.plan_length // 0 | tostring), $v,
        (.message | gsub("[\t\n]"; " ") | .[0:120])] | join("\t")' "$work/out.json"
  done
done
