#!/usr/bin/env bash
# Scale of the articulated models at 30 degrees (issue 12, item 2): per instance, `plan-solve ground --json` for
# the task's size (facts, operators, conditional effects, value-map entries, task bytes) and `plan-solve solve
# --json` under /usr/bin/time for grounding and total time, the peak RSS of the whole process and the plan,
# which `plan-solve validate` checks against the lifted model. One tab-separated line per run, the load average
# (1 min) at its start last:
#   model joints seed grounding_s total_s facts operators effects explicit map_entries stored_entries task_MB
#   peak_rss_MB status engine length optimum valid load
#
#   tools/bench/scale_shift.sh BUILD_DIR MODEL "JOINTS..." SEEDS TIME_LIMIT [ENGINE]
#   e.g. tools/bench/scale_shift.sh build conditional "50 100 200 500 1000" 1 60
set -euo pipefail
build=$1 model=$2 sizes=$3 seeds=$4 limit=$5 engine=${6:-auto}
here=$(cd "$(dirname "$0")/../.." && pwd)
ps=$build/tools/plan-solve
domain=$here/domains/articulated/$model-domain.pddl
[ "$model" = authors ] && domain=$here/domains/articulated/authors-conditional-domain.pddl
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf 'model\tjoints\tseed\tground_s\ttotal_s\tfacts\tops\teffects\texplicit\tmap_entries\tstored\ttask_MB'
printf '\trss_MB\tstatus\tengine\tlength\toptimum\tvalid\tload\n'
for j in $sizes; do
  for s in $(seq 1 "$seeds"); do
    p=$work/p.pddl
    "$ps" generate --model "$model" --joints "$j" --granularity 30 --seed "$s" --init random -o "$p"
    optimum=$(sed -n 's/^; \(optimal plan length\|plan length with downstream rotations only[^:]*\): \([0-9]*\).*/\2/p' "$p")
    load=$(cut -d' ' -f1 /proc/loadavg)
    "$ps" ground --json "$domain" "$p" > "$work/ground.json"
    rc=0
    /usr/bin/time -f '%M' -o "$work/rss" "$ps" solve --json --engine "$engine" --time-limit "$limit" "$domain" "$p" \
      > "$work/out.json" || rc=$?
    status=$(jq -r .status "$work/out.json" 2>/dev/null || echo "exit-$rc")
    valid=-
    if [ "$status" = solved ]; then
      jq -r '.plan[]' "$work/out.json" > "$work/plan"
      if "$ps" validate "$domain" "$p" "$work/plan" > /dev/null 2>&1; then valid=yes; else valid=no; fi
    fi
    rss=$(tail -1 "$work/rss")
    jq -r --slurpfile g "$work/ground.json" --arg m "$model" --arg j "$j" --arg s "$s" --arg o "$optimum" \
      --arg v "$valid" --arg rss "$rss" --arg load "$load" \
      '[$m, $j, $s, (.statistics.grounding_seconds * 1000 | round / 1000 | tostring),
        (.statistics.total_seconds * 1000 | round / 1000 | tostring),
        ($g[0].facts | tostring), ($g[0].operators | tostring), ($g[0].conditional_effects | tostring),
        ($g[0].explicit_conditional_effects | tostring), ($g[0].value_map_effects | tostring),
        ($g[0].stored_value_map_effects | tostring), ($g[0].task_bytes / 1048576 * 10 | round / 10 | tostring),
        ($rss | tonumber / 1024 | round | tostring), .status, (.engine // "-"), (.plan_length // 0 | tostring), $o,
        $v, $load] | join("\t")' "$work/out.json"
  done
done
