#!/usr/bin/env bash
# Parses every domain and problem file of an IPC folder: `plan-solve validate --verbose DOMAIN PROBLEM <empty plan>`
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
    out=$("$ps" validate --verbose "$domain" "$dir/$problem" "$empty_plan" 2>&1 >/dev/null)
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
# A domain file no problem uses (miconic-fulladl/orig-domain.pddl): read it with its folder's first problem;
# it parses when no error is located in it (the pair may still disagree, e.g. on the domain name).
unused_ok=0 unused=0
for domain in $(find "$ipc" -name '*domain*.pddl' | sort); do
  [ -n "${domain_seen[$domain]:-}" ] && continue
  unused=$((unused + 1))
  dir=$(dirname "$domain")
  first=$(ls "$dir" | grep '\.pddl$' | grep -v domain | sort -V | head -1)
  out=$("$ps" validate "$domain" "$dir/$first" "$empty_plan" 2>&1 >/dev/null)
  if grep -q "^$domain:[0-9]*:[0-9]*: error" <<<"$out"; then
    echo "FAILED $domain: $(grep "^$domain:" <<<"$out" | head -1)"
  else
    unused_ok=$((unused_ok + 1))
  fi
done
echo "domain files used by a problem: ${#domain_ok[@]} of ${#domain_seen[@]} parse"
echo "domain files no problem uses: $unused_ok of $unused parse"
echo "problem files: $problems_ok of $problems parse"
echo "warnings by kind (count, first words):"
sed -E "s/'[^']*'/'...'/g; s/[0-9]+/N/g" "$warnings" | cut -c1-110 | sort | uniq -c | sort -rn
