#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# case_runs.sh — one `slewlife run` of every shipped case (cases/*.xml) into OUT: OUT/NAME.pdf,
# its results OUT/NAME.json and CSVs beside it, its exit status in OUT/NAME.rc, its stderr in
# OUT/NAME.err.  The ctest fixture case_runs (CMakeLists.txt) that schema and report_text read:
# both checked the outputs of the same command on the same cases, each running it itself (under
# ASan + UBSan the shipped cases' runs were about a sixth of each test's time); each test still
# judges every run itself (its exit status, its files), and without OUT given runs this itself.
# Ends 0 once every case was run (a run's own failure is the tests' to report), 1 when OUT cannot
# be made.
# usage: case_runs.sh path/to/slewlife OUT   (from the source folder)
set -u
SL=$1
OUT=$2
rm -rf "$OUT" && mkdir -p "$OUT" || { echo "case_runs: cannot make $OUT" >&2; exit 1; }
export SOURCE_DATE_EPOCH=1765584000
k=0
for c in cases/*.xml; do
  name=$(basename "$c" .xml)
  "$SL" run "$c" -o "$OUT/$name.pdf" --json "$OUT/$name.json" >/dev/null 2>"$OUT/$name.err"
  echo $? > "$OUT/$name.rc"
  k=$((k + 1))
done
echo "case_runs: $k shipped cases run into $OUT"
