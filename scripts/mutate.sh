#!/usr/bin/env bash
# Mutation check: applies each small deliberate bug of scripts/mutations.txt to the source, one at
# a time, rebuilds the test executables it names, runs the ctest tests it names, and reports
# whether the suite caught the bug (some test failed or timed out) or missed it.
#
#   scripts/mutate.sh              all mutations
#   scripts/mutate.sh ID...        only these (ids from mutations.txt)
#   scripts/mutate.sh --list       the ids and descriptions, nothing built
#
# A developer tool, not part of CI (each mutation rebuilds a library and its test executables).
# Refuses to run on a tree with uncommitted changes; every mutated file is restored on exit,
# Ctrl-C and failure alike. Fails (exit 2) when a snippet no longer occurs exactly once in its file,
# or when the unmutated tests do not pass.
# Environment: SV_BUILD_DIR (default build; configured here when absent), SV_MUTATE_TIMEOUT (per
# test, s; default 900), SV_JOBS (build and ctest parallelism; default all cores), SV_MUTATE_REPORT
# (also write the result table, Markdown, to this file). Every failing test of every mutation is
# listed in $SV_BUILD_DIR/mutate-failures.txt.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
list="$root/scripts/mutations.txt"
build=${SV_BUILD_DIR:-$root/build}
timeout_s=${SV_MUTATE_TIMEOUT:-900}
jobs=${SV_JOBS:-$(nproc)}

# ---- Parse mutations.txt into parallel arrays (format: see the file's header) ----
ids=() files=() targets=() tests=() whats=() froms=() tos=()
while IFS= read -r line || [ -n "$line" ]; do
  case "$line" in
    '#'* | '') continue ;;
    '['*']') ids+=("${line:1:${#line}-2}"); files+=(""); targets+=(""); tests+=(""); whats+=(""); froms+=(""); tos+=("") ;;
    *)
      [ ${#ids[@]} -gt 0 ] || { echo "mutations.txt: '$line' before the first [id]" >&2; exit 2; }
      key=${line%%:*} value=${line#*: } n=$((${#ids[@]} - 1))
      case "$key" in
        file) files[n]=$value ;; build) targets[n]=$value ;; tests) tests[n]=$value ;;
        what) whats[n]=$value ;; from) froms[n]=$value ;; to) tos[n]=$value ;;
        *) echo "mutations.txt: unknown key '$key' in [${ids[n]}]" >&2; exit 2 ;;
      esac ;;
  esac
done <"$list"

if [ "${1:-}" = "--list" ]; then
  for i in "${!ids[@]}"; do printf '%-32s %s\n' "${ids[i]}" "${whats[i]}"; done
  exit 0
fi

# The selection: all, or the ids given.
selected=()
if [ $# -eq 0 ]; then
  selected=("${!ids[@]}")
else
  for want in "$@"; do
    found=""
    for i in "${!ids[@]}"; do [ "${ids[i]}" = "$want" ] && found=$i; done
    [ -n "$found" ] || { echo "mutate.sh: no mutation '$want' in $list" >&2; exit 2; }
    selected+=("$found")
  done
fi

# Replaces `from` by `to` (both with \n for a line break) in FILE, in place; exit 3 unless `from`
# occurs exactly once. With CHECK only counts.
apply() {  # apply MODE FILE FROM TO
  python3 - "$@" <<'EOF'
import sys
mode, path, old, new = sys.argv[1], sys.argv[2], sys.argv[3].replace("\\n", "\n"), sys.argv[4].replace("\\n", "\n")
text = open(path, encoding="utf-8").read()
if text.count(old) != 1:
    sys.exit(3)
if mode == "apply":
    open(path, "w", encoding="utf-8").write(text.replace(old, new))
EOF
}

# ---- Checks before anything is touched ----
bad=0
for i in "${selected[@]}"; do
  for field in files targets tests whats froms tos; do
    eval "v=\${$field[i]}"
    [ -n "$v" ] || { echo "mutations.txt: [${ids[i]}] has no ${field%s}" >&2; bad=1; }
  done
  [ -f "$root/${files[i]}" ] || { echo "mutations.txt: [${ids[i]}]: no file ${files[i]}" >&2; bad=1; continue; }
  apply check "$root/${files[i]}" "${froms[i]}" "" ||
    { echo "mutations.txt: [${ids[i]}]: the snippet does not occur exactly once in ${files[i]}: '${froms[i]}'" >&2; bad=1; }
done
[ $bad -eq 0 ] || exit 2
if [ -n "$(git -C "$root" status --porcelain)" ]; then
  echo "mutate.sh: the tree has uncommitted changes (git status); commit or stash them first" >&2
  exit 2
fi

backup=$(mktemp -d)
mutated=""
restore() {
  if [ -n "$mutated" ]; then
    cp "$backup/file" "$root/$mutated"
    echo "mutate.sh: restored $mutated" >&2
    mutated=""
  fi
}
trap 'restore; rm -rf "$backup"' EXIT
trap 'exit 130' INT TERM

if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi

# Runs the ctest tests matching REGEX; prints the names of those that failed or timed out.
failing_tests() {  # failing_tests REGEX
  local log="$backup/ctest.log"
  ctest --test-dir "$build" -R "$1" -j "$jobs" --timeout "$timeout_s" >"$log" 2>&1 || true
  grep -q "tests passed" "$log" || { echo "mutate.sh: ctest ran no tests for '$1'" >&2; cat "$log" >&2; exit 2; }
  sed -n '/The following tests FAILED:/,$p' "$log" | sed -n 's/^[[:space:]]*[0-9]* - \([^ ]*\) (.*$/\1/p'
}

# ---- The unmutated suite must pass, or "caught" means nothing ----
all_targets=$(printf '%s\n' "${selected[@]}" | while read -r i; do echo "${targets[i]}"; done | tr ' ' '\n' | sort -u | xargs)
all_tests=$(for i in "${selected[@]}"; do echo "${tests[i]}"; done | sort -u | paste -sd '|')
start=$(date +%s)
echo "== baseline: building $all_targets"
# shellcheck disable=SC2086
cmake --build "$build" -j "$jobs" --target $all_targets >"$backup/build.log" 2>&1 || { cat "$backup/build.log" >&2; exit 2; }
base_failures=$(failing_tests "$all_tests")
if [ -n "$base_failures" ]; then
  echo "mutate.sh: tests fail without any mutation:" >&2
  echo "$base_failures" >&2
  exit 2
fi
echo "== baseline passes ($(( $(date +%s) - start )) s)"

# ---- One mutation at a time ----
rows=() missed=() caught=0
details="$build/mutate-failures.txt"
: >"$details"
for i in "${selected[@]}"; do
  t0=$(date +%s)
  cp "$root/${files[i]}" "$backup/file"
  mutated=${files[i]}
  apply apply "$root/${files[i]}" "${froms[i]}" "${tos[i]}"
  # shellcheck disable=SC2086
  if ! cmake --build "$build" -j "$jobs" --target ${targets[i]} >"$backup/build.log" 2>&1; then
    restore
    echo "mutate.sh: [${ids[i]}] does not compile (fix the mutation):" >&2
    tail -20 "$backup/build.log" >&2
    exit 2
  fi
  failures=$(failing_tests "${tests[i]}")
  restore
  echo "${ids[i]}:" $failures >>"$details"
  dt=$(( $(date +%s) - t0 ))
  if [ -n "$failures" ]; then
    caught=$((caught + 1))
    shown=$(echo "$failures" | head -3 | paste -sd ',' | sed 's/,/, /g')
    more=$(( $(echo "$failures" | wc -l) - 3 ))
    [ $more -gt 0 ] && shown="$shown (+$more)"
    result="caught" by=$shown
  else
    result="MISSED" by="-"
    missed+=("${ids[i]}")
  fi
  printf '%-32s %-7s %4d s  %s\n' "${ids[i]}" "$result" "$dt" "$by"
  rows+=("| ${ids[i]} | ${whats[i]} | $result | $by |")
done

# Leave the build matching the restored source.
# shellcheck disable=SC2086
cmake --build "$build" -j "$jobs" --target $all_targets >/dev/null 2>&1 || true
total=${#selected[@]}
summary="$total mutations: $caught caught, ${#missed[@]} missed"
[ ${#missed[@]} -eq 0 ] || summary="$summary (${missed[*]})"
summary="$summary; $(( $(date +%s) - start )) s"
echo "== $summary"
if [ -n "${SV_MUTATE_REPORT:-}" ]; then
  { echo "| mutation | bug | result | caught by |"; echo "|---|---|---|---|"; printf '%s\n' "${rows[@]}"; echo; echo "$summary"; } >"$SV_MUTATE_REPORT"
fi
[ ${#missed[@]} -eq 0 ]
