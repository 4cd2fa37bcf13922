#!/usr/bin/env bash
# Articulated-object runs through the command line, as a user would make them: `plan-solve generate` writes the
# instance (its header carries the closed-form optimum), `plan-solve solve --json` plans under the time limit
# (parsing and grounding included), `plan-solve validate` checks the plan. One tab-separated line per run:
#   model joints granularity seed status engine wall_s total_s grounding_s search_s expanded length optimum valid
#
#   tools/bench/articulated_grid.sh BUILD_DIR MODEL "JOINTS..." "GRANULARITIES..." SEEDS TIME_LIMIT [ENGINE] [INIT]
#   e.g. tools/bench/articulated_grid.sh build conditional "5 10 15 20" "90 60 30" 3 30
#   MODEL: basic, conditional, authors or two-sided (for the last two, `optimum` is the downstream-only optimum,
#   an upper bound on theirs)
set -euo pipefail
build=$1 model=$2 sizes=$3 grans=$4 seeds=$5 limit=$6 engine=${7:-auto} init=${8:-straight}
here=$(cd "$(dirname "$0")/../.." && pwd)
ps=$build/tools/plan-solve
domain=$here/domains/articulated/$model-domain.pddl
[ "$model" = authors ] && domain=$here/domains/articulated/authors-conditional-domain.pddl
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for g in $grans; do
  for j in $sizes; do
    for s in $(seq 1 "$seeds"); do
      p=$work/p.pddl
      "$ps" generate --model "$model" --joints "$j" --granularity "$g" --seed "$s" --init "$init" -o "$p"
      # the closed-form optimum; for authors/two-sided, the downstream-only optimum (an upper bound on theirs)
      optimum=$(sed -n 's/^; \(optimal plan length\|plan length with downstream rotations only[^:]*\): \([0-9]*\).*/\2/p' "$p")
      start=$(date +%s.%N)
      rc=0
      "$ps" solve --json --engine "$engine" --time-limit "$limit" "$domain" "$p" > "$work/out.json" || rc=$?
      wall=$(echo "$(date +%s.%N) - $start" | bc)
      status=$(jq -r .status "$work/out.json" 2>/dev/null || echo "exit-$rc")
      valid=-
      if [ "$status" = solved ]; then
        jq -r '.plan[]' "$work/out.json" > "$work/plan"
        if "$ps" validate "$domain" "$p" "$work/plan" > /dev/null 2>&1; then valid=yes; else valid=no; fi
      fi
      jq -r --arg m "$model" --arg j "$j" --arg g "$g" --arg s "$s" --arg w "$wall" --arg o "$optimum" \
        --arg v "$valid" '[$m, $j, $g, $s, .status, .engine, ($w | tonumber * 1000 | round / 1000 | tostring),
          (.statistics.total_seconds * 1000 | round / 1000 | tostring),
          (.statistics.grounding_seconds * 1000 | round / 1000 | tostring),
          (.statistics.search_seconds * 1000 | round / 1000 | tostring),
          (.statistics.expanded | tostring), (.plan_length // 0 | tostring), $o, $v] | join("\t")' "$work/out.json"
    done
  done
done
