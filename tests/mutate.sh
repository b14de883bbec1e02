#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# mutate.sh — the mutation check: does the test suite fail for the right reason?
# Copies the repository (git ls-files: the tracked files and the untracked ones that are not
# ignored, as they are in the working tree) and the mutation list to a scratch folder once,
# builds there once (Release: only the executables the chosen tests run, no bench nor layer
# check), checks that the chosen tests pass there, then for each mutation of tests/mutations.txt:
# applies it (refused when its fixed string does not occur exactly once), rebuilds
# incrementally, runs the tests, records "killed" (a build or a test failed) or "survived"
# (every test passed), and puts the file back (the rebuild of the restored file happens with the
# next mutation's build, and once more at the end).  The repository itself is never touched.
#
# Tests run: the labels unit|cases|report|cli (MUTATE_LABELS), in stages (tests/mutations.py
# plan), each only when the one before passed and each building only its own executables first:
# the likely killers (the test that killed this mutation last time, remembered in
# ${XDG_CACHE_HOME:-~/.cache}/slewlife-mutate/killers, or MUTATE_CACHE: for the order only; and
# the quick unit tests named after the mutated file or its stage), the other quick unit tests
# (MUTATE_FIRST; quick: under 0.2 of the longest one's baseline time, MUTATE_QUICK), the slower
# unit tests (state, raceway_bucket), the other labels' tests (cli, report and cases: minutes of
# CPU), all stopping at the first failure; then rainflow's ring-downs of 10^5 and 10^6 and numfmt
# (MUTATE_SLOW).  A mutation "survived" only when every one of them passed; a test running 10
# times its stage's longest baseline time fails (a hang).  Left out: bad-input (about 2 min of
# CPU a run), memcheck, install, docs.
#
# usage: tests/mutate.sh [NAME...]     (no NAME: every mutation of the list)
# env:   MUTATIONS=FILE (default tests/mutations.txt), JOBS=2, MUTATE_LABELS, MUTATE_FIRST, MUTATE_SLOW,
#        MUTATE_QUICK, MUTATE_CACHE, KEEP=1 keeps the scratch folder (its path is printed)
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

# the list and its tool as they are now: the repository may be edited during a long run
cp "$LIST" "$WORK/list" && cp "$ROOT/tests/mutations.py" "$WORK/mutations.py" || exit 2
LIST=$WORK/list
PLAN=$WORK/mutations.py
export MUTATE_LABELS="$LABELS" MUTATE_FIRST="$FIRST" MUTATE_SLOW="$SLOW"
# build the executables TARGETS (a space-separated list; "all": every one the chosen tests run),
# not the benches nor the layer checks
build() {
  if [ "$1" = all ]; then
    set -- $("$PY" "$PLAN" plan "$BUILD" - - | cut -f2 | tr ' ' '\n' | grep -v '^-$' | sort -u)
  fi
  [ $# -eq 0 ] || cmake --build "$BUILD" -j "$JOBS" --target "$@" >"$LOG/build" 2>&1 </dev/null
}
# build and run the tests of the mutation NAME of FILE (tests/mutations.py plan: stages, each
# only when the one before passed: the likely killers (last time's, the quick unit tests named
# after the file), the other quick unit tests, the slower unit tests, the other labels' tests,
# the slow ones; each stage's executables built just before it); 0 = every test built and
# passed, 1 = a test failed (its name in $LOG/failed), 3 = a build failed
run_tests() {
  : >"$LOG/failed"
  rm -f "$LOG"/ctest*
  "$PY" "$PLAN" plan "$BUILD" "$1" "$2" >"$LOG/plan" || return 3
  i=0
  while IFS="$tab" read -r regex targets stop timeout; do
    i=$((i + 1))
    [ "$targets" = - ] && targets=""
    build $targets || return 3
    flag=""; [ "$stop" = 1 ] && flag=--stop-on-failure
    [ "$timeout" = 0 ] || flag="$flag --timeout $timeout"
    (cd "$BUILD" && ctest -R "$regex" $flag -j "$JOBS" >"$LOG/ctest$i" 2>&1 </dev/null) || {
      sed -n 's/^[[:space:]]*[0-9]* - \([^ ]*\) (.*)$/\1/p' "$LOG/ctest$i" | sort -u | tr '\n' ' ' >"$LOG/failed"
      return 1
    }
  done <"$LOG/plan"
  return 0
}
tab=$(printf '\t')

echo "mutation check of $ROOT: building a scratch copy (Release, -j $JOBS)"
cmake -S "$SRC" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >"$LOG/configure" 2>&1 || { cat "$LOG/configure"; exit 2; }
(cd "$BUILD" && ctest --show-only=json-v1 >mutate-tests.json 2>"$LOG/listing" &&
  cmake --build . --target help >mutate-targets.txt 2>>"$LOG/listing") || { cat "$LOG/listing"; exit 2; }
build all || { cat "$LOG/build"; echo "mutate.sh: the unmutated copy does not build" >&2; exit 2; }
run_tests - -; r=$?
if [ $r -ne 0 ]; then
  cat "$LOG"/build "$LOG"/ctest* 2>/dev/null >&2
  echo "mutate.sh: the unmutated suite fails ($(cat "$LOG/failed")): nothing to measure" >&2
  exit 2
fi
# the baseline's seconds (mutations.py plan; none when the labels chose no test)
cp "$BUILD/Testing/Temporary/CTestCostData.txt" "$BUILD/mutate-seconds.txt" 2>/dev/null || : >"$BUILD/mutate-seconds.txt"
echo "tests: ctest -L '$LABELS' (first the likely killers, then the quick '$FIRST' tests, the slower ones, the other labels' tests, each without '$SLOW' and stopping at the first failure, then '$SLOW'); baseline passes ($(($(date +%s) - start)) s)"

# tests/mutations.py apply FILE FIND REPLACE: exactly one occurrence, or exit 3 with the count
# (the rule tests/mutations.py check, the ctest mutation_anchors, applies to the whole list)
APPLY=$PLAN

killed=0; survived=0; refused=0; total=0; survivors=""; refusals=""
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
  run_tests "$file" "$name"
  case $? in
    0) how="every test passes"; result=survived ;;
    3) how="the build fails"; result=killed ;;
    *) how="failed: $(cat "$LOG/failed")"; result=killed
       first_failed=$(cut -d' ' -f1 "$LOG/failed")
       [ -z "$first_failed" ] || "$PY" "$PLAN" remember "$name" "$first_failed" ;;
  esac
  cp "$WORK/orig" "$SRC/$file" && touch "$SRC/$file" # back, newer than its object: rebuilt next time
  if [ $result = killed ]; then killed=$((killed + 1)); else survived=$((survived + 1)); survivors="$survivors $name"; fi
  printf '%-9s %-36s %-24s %4ss  %s\n' "$result" "$name" "$file" "$(($(date +%s) - t0))" "$how"
done <"$LIST"
build all || { cat "$LOG/build"; echo "mutate.sh: the restored copy does not build" >&2; exit 2; }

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
