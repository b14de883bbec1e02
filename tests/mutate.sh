#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# mutate.sh — the mutation check: does the test suite fail for the right reason?
# Copies the repository (git ls-files: the tracked files and the untracked ones that are not
# ignored, as they are in the working tree) to a scratch folder once, builds it once (Release),
# checks that the chosen tests pass there, then for each mutation of tests/mutations.txt:
# applies it (refused when its fixed string does not occur exactly once), rebuilds
# incrementally, runs the tests, records "killed" (a build or a test failed) or "survived"
# (every test passed), and puts the file back (the rebuild of the restored file happens with the
# next mutation's build, and once more at the end).  The repository itself is never touched.
#
# Tests run: the labels unit|cases|report|cli (MUTATE_LABELS), in three stages, each only when
# the one before passed: the unit tests (MUTATE_FIRST) but the slow rainflow parts and numfmt, then
# the other labels' tests (cli, report and cases: a minute or more of CPU), both stopping at the
# first failure; then rainflow's ring-downs of 10^5 and 10^6 and numfmt (MUTATE_SLOW).  Left out: bad-input (about 2 min of CPU a
# run), memcheck, install, docs.
#
# usage: tests/mutate.sh [NAME...]     (no NAME: every mutation of the list)
# env:   MUTATIONS=FILE (default tests/mutations.txt), JOBS=2, MUTATE_LABELS, MUTATE_FIRST, MUTATE_SLOW,
#        KEEP=1 keeps the scratch folder (its path is printed)
# Prints one line per mutation, then "mutations: N killed, M survived, R refused of K in S s" and
# "mutation score: N/K killed = P %"; exits 0 when every mutation was killed, 1 when one survived
# or was refused, 2 when the unmutated copy does not build or its suite fails.
# The anchors alone (each FIND once in its FILE, no build): python3 tests/mutations.py check
# Run on demand (make mutate), not by make test: 46 mutations took 30 min 6 s here (2 cores
# shared by other builds, load about 12; the baseline 7 min, a killed mutation 8-40 s, one
# killed in the cli/report stage up to 2.5 min; all killed).
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
LIST=${MUTATIONS:-$ROOT/tests/mutations.txt}
JOBS=${JOBS:-2}
LABELS=${MUTATE_LABELS:-unit|cases|report|cli}
SLOW=${MUTATE_SLOW:-^(rainflow_ringdown_100k|rainflow_ringdown_1m|numfmt)\$}
FIRST=${MUTATE_FIRST:-unit}
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
[ -f "$LIST" ] || { echo "mutate.sh: no mutation list $LIST" >&2; exit 2; }

WORK=$(mktemp -d "${TMPDIR:-/tmp}/slewlife-mutate.XXXXXX") || exit 2
if [ "${KEEP:-0}" = 1 ]; then echo "scratch folder: $WORK"; else trap 'rm -rf "$WORK"' EXIT; fi
trap 'exit 130' INT TERM
SRC=$WORK/src
BUILD=$WORK/build
LOG=$WORK/log
mkdir -p "$SRC" "$LOG"
start=$(date +%s)

# the copy: what git would commit from the working tree (no build folders, no reports)
(cd "$ROOT" && git ls-files -z --cached --others --exclude-standard | tar --null -T - -cf - 2>/dev/null) |
  tar -xf - -C "$SRC" || { echo "mutate.sh: copying the repository failed" >&2; exit 2; }

build() {
  cmake --build "$BUILD" -j "$JOBS" >"$LOG/build" 2>&1
}
# run the tests; 0 = all passed; the failed tests' names in $LOG/failed.  Three stages, each
# only when the one before passed: the FIRST label's fast tests (most mutations die here, in
# seconds), the other labels' tests but the slow ones, then the slow ones
run_tests() {
  : >"$LOG/failed"
  rm -f "$LOG"/ctest1 "$LOG"/ctest2 "$LOG"/ctest3
  (cd "$BUILD" && ctest -L "$FIRST" -E "$SLOW" --stop-on-failure -j "$JOBS" >"$LOG/ctest1" 2>&1)
  r=$?
  if [ $r -eq 0 ]; then
    (cd "$BUILD" && ctest -L "$LABELS" -LE "$FIRST" -E "$SLOW" --stop-on-failure -j "$JOBS" >"$LOG/ctest2" 2>&1)
    r=$?
  fi
  if [ $r -eq 0 ]; then
    (cd "$BUILD" && ctest -L "$LABELS" -R "$SLOW" -j "$JOBS" >"$LOG/ctest3" 2>&1)
    r=$?
  fi
  cat "$LOG"/ctest1 "$LOG"/ctest2 "$LOG"/ctest3 2>/dev/null | sed -n 's/^[[:space:]]*[0-9]* - \([^ ]*\) (.*)$/\1/p' |
    sort -u | tr '\n' ' ' >"$LOG/failed"
  return $r
}

echo "mutation check of $ROOT: building a scratch copy (Release, -j $JOBS)"
cmake -S "$SRC" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >"$LOG/configure" 2>&1 || { cat "$LOG/configure"; exit 2; }
build || { cat "$LOG/build"; echo "mutate.sh: the unmutated copy does not build" >&2; exit 2; }
if ! run_tests; then
  cat "$LOG"/ctest1 "$LOG"/ctest2 "$LOG"/ctest3 2>/dev/null >&2
  echo "mutate.sh: the unmutated suite fails ($(cat "$LOG/failed")): nothing to measure" >&2
  exit 2
fi
echo "tests: ctest -L '$LABELS' (first '$FIRST', then the others, each without '$SLOW' and stopping at the first failure, then '$SLOW'); baseline passes ($(($(date +%s) - start)) s)"

# tests/mutations.py apply FILE FIND REPLACE: exactly one occurrence, or exit 3 with the count
# (the rule tests/mutations.py check, the ctest mutation_anchors, applies to the whole list)
APPLY=$ROOT/tests/mutations.py

killed=0; survived=0; refused=0; total=0; survivors=""; refusals=""
tab=$(printf '\t')
while IFS="$tab" read -r file find repl name rest; do
  case $file in ''|'#'*) continue ;; esac
  if [ $# -gt 0 ]; then # only the names given
    want=0; for a in "$@"; do [ "$a" = "$name" ] && want=1; done
    [ $want = 1 ] || continue
  fi
  total=$((total + 1))
  t0=$(date +%s)
  if [ -z "$name" ] || [ -n "$rest" ] || [ ! -f "$SRC/$file" ]; then
    refused=$((refused + 1)); refusals="$refusals ${name:-line$total}"
    printf 'REFUSED   %-36s %s: not FILE<TAB>FIND<TAB>REPLACE<TAB>NAME or no such file\n' "${name:-?}" "$file"
    continue
  fi
  cp -p "$SRC/$file" "$WORK/orig"
  if ! count=$("$PY" "$APPLY" apply "$SRC/$file" "$find" "$repl"); then
    refused=$((refused + 1)); refusals="$refusals $name"
    printf 'REFUSED   %-36s %s: the fixed string occurs %s times, not once\n' "$name" "$file" "${count:-?}"
    continue
  fi
  if ! build; then
    how="the build fails"; result=killed
  elif run_tests; then
    how="every test passes"; result=survived
  else
    how="failed: $(cat "$LOG/failed")"; result=killed
  fi
  cp "$WORK/orig" "$SRC/$file" && touch "$SRC/$file" # back, newer than its object: rebuilt next time
  if [ $result = killed ]; then killed=$((killed + 1)); else survived=$((survived + 1)); survivors="$survivors $name"; fi
  printf '%-9s %-36s %-24s %4ss  %s\n' "$result" "$name" "$file" "$(($(date +%s) - t0))" "$how"
done <"$LIST"
build || { cat "$LOG/build"; echo "mutate.sh: the restored copy does not build" >&2; exit 2; }

elapsed=$(($(date +%s) - start))
echo "mutations: $killed killed, $survived survived, $refused refused of $total in $elapsed s ($((elapsed / 60)) min $((elapsed % 60)) s)"
[ -z "$survivors" ] || echo "survivors:$survivors"
[ -z "$refusals" ] || echo "refused:$refusals"
if [ $total -gt 0 ]; then
  echo "mutation score: $killed/$total killed = $((100 * killed / total)) % (survived $survived, refused $refused)"
else
  echo "mutation score: no mutation selected"
fi
[ $survived -eq 0 ] && [ $refused -eq 0 ]
