#!/usr/bin/env bash
# Parses every domain and problem file of an IPC folder: `plan-solve validate DOMAIN PROBLEM <empty plan>`
# reads and checks both files (and compiles the lifted task) without grounding; exit 2 is "bad input". Prints
# each failure verbatim, then the counts and the warnings seen, by kind.
#
#   tools/bench/parse_ipc.sh BUILD_DIR IPC_DIR
#
# Problems are paired with their domain as tools/bench/ipc_sweep.sh pairs them (domain.pddl, pNN-domain.pddl,
# domain_pNN.pddl).
set -uo pipefail
build=$1 ipc=$2
ps=$build/tools/plan-solve
empty_plan=$(mktemp)
warnings=$(mktemp)
trap 'rm -f "$empty_plan" "$warnings"' EXIT
domain_for() {
  local dir=$1 stem=$2
  if [ -f "$dir/$stem-domain.pddl" ]; then echo "$dir/$stem-domain.pddl"
  elif [ -f "$dir/${stem%%-*}-domain.pddl" ]; then echo "$dir/${stem%%-*}-domain.pddl"
  elif [ -f "$dir/domain_$stem.pddl" ]; then echo "$dir/domain_$stem.pddl"
  else echo "$dir/domain.pddl"; fi
}
problems_ok=0 problems=0
declare -A domain_ok domain_seen
for dir in "$ipc"/*/; do
  dir=${dir%/}
  for problem in $(ls "$dir" | grep '\.pddl$' | grep -v domain | sort -V); do
    domain=$(domain_for "$dir" "${problem%.pddl}")
    problems=$((problems + 1))
    domain_seen[$domain]=1
    out=$("$ps" validate "$domain" "$dir/$problem" "$empty_plan" 2>&1)
    rc=$?
    grep -o 'warning: .*' <<<"$out" >>"$warnings"
    if [ $rc = 2 ] || [ $rc -ge 64 ]; then
      echo "FAILED $dir/$problem (exit $rc): $(head -3 <<<"$out" | tr '\n' ' ')"
      grep -q "^$domain:[0-9]*:[0-9]*: error" <<<"$out" || domain_ok[$domain]=1
    else
      problems_ok=$((problems_ok + 1))
      domain_ok[$domain]=1
    fi
  done
done
domains_total=$(find "$ipc" -name '*.pddl' | grep -c domain)
echo "domain files: ${#domain_ok[@]} of ${#domain_seen[@]} used (of $domains_total in the folder) parse"
echo "problem files: $problems_ok of $problems parse"
echo "warnings by kind (count, first words):"
sed -E "s/'[^']*'/'...'/g; s/[0-9]+/N/g" "$warnings" | cut -c1-110 | sort | uniq -c | sort -rn
