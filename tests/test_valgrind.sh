#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_valgrind.sh — the reference cases under valgrind memcheck: no invalid access, no use
# of uninitialised memory, no definite leak of slewlife's own (font caches suppressed, see
# tests/valgrind.supp); `check` for every case and `run` for the default case, `rainflow` and
# a refused case.  With CASE arguments, `check` of those cases alone (the build gives each
# reference case its own ctest, valgrind_CASE, so that ctest -j runs them side by side, and the
# commands their own, valgrind_commands: the last argument `commands`).
# With `short CASE`, `run` of a shortened copy of CASE made here from the shipped file (so it
# follows that file): memcheck proves the absence of invalid accesses, uninitialised reads and
# leaks along the code paths a case takes, and where a case pays for its size rather than for
# its paths the copy takes the same paths at a fraction of the cost (valgrind runs 50 to 70 times
# slower): excavator-soft-sector (72 s of 368 in the release ctest, the most) at a fifth of its
# samples (step 0.05 s: 361 of 1801, every phase of the cycle) and 61 balls of 40 mm instead of
# 97 of 35 (its cost is the flexible rings' setup, whose Galerkin system has 4 Z + 1 unknowns,
# not its samples: at step 0.05 with 97 balls memcheck took 64 s of CPU of the whole case's ~70);
# the flexible rings on both structures, the bolts on them, the raceway checks and a passing
# verdict as the shipped case; excavator-measured the first of its three recorded cycles (1801
# of 5401 rows: the same reader, columns and mapping).  The full cases run under ASan + UBSan
# (reference_cases) and are compared with their CASE.expected in both builds.
# usage: test_valgrind.sh path/to/slewlife [CASE.xml... | commands | short CASE.xml]   (from the source folder)
set -u
SL=$1
shift
if ! command -v valgrind >/dev/null 2>&1; then
  echo "test_valgrind: valgrind is not installed (make setup installs it)" >&2
  exit 1
fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
VG="valgrind -q --error-exitcode=9 --leak-check=full --errors-for-leak-kinds=definite --suppressions=tests/valgrind.supp"
status=0
what="check, run, rainflow and a refusal are"
if [ "$#" = 2 ] && [ "$1" = short ]; then # run of a shortened copy of one case (above)
  mkdir -p "$T/cases"
  name=$(basename "$2" .xml)
  copy="$T/cases/$name.xml"
  case $name in
    excavator-soft-sector)
      sed -e 's/<cycle name="truck-loading" step="0.01">/<cycle name="truck-loading" step="0.05">/' \
          -e 's/element-diameter="35" elements-per-row="97"/element-diameter="40" elements-per-row="61"/' "$2" > "$copy" ;;
    excavator-measured)
      sed "s|catalogue=\"../standards/|catalogue=\"$(pwd)/standards/|" "$2" > "$copy"
      awk '/^#/ || /^[a-z]/ || n++ < 1801' "$(dirname "$2")/$name.csv" > "$T/cases/$name.csv" ;;
    *) echo "FAIL: no shortened copy of $2" >&2; exit 1 ;;
  esac
  # each edit must take: the copy differs from the case (else it would run the whole case, or none)
  if cmp -s "$2" "$copy" || { [ "$name" = excavator-soft-sector ] && ! grep -q 'elements-per-row="61"' "$copy"; } ||
     { [ "$name" = excavator-soft-sector ] && ! grep -q 'step="0.05"' "$copy"; } ||
     { [ "$name" = excavator-measured ] && [ "$(grep -c '^[0-9-]' "$T/cases/$name.csv")" != 1801 ]; }; then
    echo "FAIL: the shortened copy of $2 was not made (the case changed?)" >&2; exit 1
  fi
  $VG "$SL" run "$copy" -q -o "$T/r.pdf" >"$T/out" 2>"$T/err"; rc=$?
  # 0 or 1 (a check fails: every output written); 9 is valgrind's
  [ "$rc" -le 1 ] && [ -s "$T/r.json" ] || { status=1; echo "FAIL: run of the shortened $2 under valgrind: exit $rc" >&2; cat "$T/err" >&2; }
  [ "$status" = 0 ] && echo "test_valgrind: run of a shortened $2 is memcheck-clean"
  exit $status
fi
if [ "$#" = 0 ] || [ "$1" != commands ]; then # every case (no CASE), or the cases given
  $VG "$SL" check "$@" >"$T/out" 2>"$T/err" || { status=1; echo "FAIL: check $* under valgrind" >&2; cat "$T/err" >&2; }
  [ "$#" = 0 ] || what="check $* is"
fi
if [ "$#" = 0 ] || [ "$1" = commands ]; then
  $VG "$SL" run cases/excavator-working-cycle.xml -o "$T/r.pdf" >"$T/out" 2>"$T/err" || { status=1; echo "FAIL: run under valgrind" >&2; cat "$T/err" >&2; }
  printf '%s\n' -2 1 -3 5 -1 3 -4 4 -2 > "$T/astm.csv"
  $VG "$SL" rainflow "$T/astm.csv" --sn EN1993-1-9:71 --stress-factor 1 >"$T/out" 2>"$T/err" || { status=1; echo "FAIL: rainflow under valgrind" >&2; cat "$T/err" >&2; }
  $VG "$SL" validate tests/bad-input/joint-jump.xml >"$T/out" 2>"$T/err"
  [ $? = 2 ] || { status=1; echo "FAIL: a refused case under valgrind" >&2; cat "$T/err" >&2; }
  [ "$#" = 0 ] || what="run, rainflow and a refusal are"
fi
[ "$status" = 0 ] && echo "test_valgrind: $what memcheck-clean"
exit $status
