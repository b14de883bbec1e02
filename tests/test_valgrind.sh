#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_valgrind.sh — the reference cases under valgrind memcheck: no invalid access, no use
# of uninitialised memory, no definite leak of slewlife's own (font caches suppressed, see
# tests/valgrind.supp); `check` for every case and `run` for the default case, `rainflow` and
# a refused case.  With CASE arguments, `check` of those cases alone (the build gives each
# reference case its own ctest, valgrind_CASE, so that ctest -j runs them side by side, and the
# commands their own, valgrind_commands: the last argument `commands`).
# usage: test_valgrind.sh path/to/slewlife [CASE.xml... | commands]   (from the source folder)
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
