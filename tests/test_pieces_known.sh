#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_pieces_known.sh — a bucketed measured history that repeats itself bit for bit, split: the
# raceway pass keeps the figures of each load it has solved (raceway_pass.h SL_RACEWAY_PASS_KNOWN),
# which must change only what it solves, never a figure.  The history: the synthetic working cycle
# of measured_h5gen --synthetic (an 18 s cycle at 0.01 s) 50 times over, 90001 samples (22 a time
# bucket: bucketed; SLEWLIFE_TEST_ROWS=n for another length), each period's rows the same text (the
# phase from the row's index modulo 1800).  At this length a pass that kept a load's first solve for
# the later samples of that load while solving from warm starts (the rule taken out in 4f968a9) gives
# 7 pieces another governing sample; main's pass before the rule governs after the first period.
# Checked against that cycle's own properties, not the program's output: every candidate's
# governing pressure and edge reach lie in the first period (of equal loads the first sample
# governs), and 1, 2 and 7 pieces (`run --state --piece=I/N`, merged in reverse order) give the
# one run's outputs byte for byte (the reference is that one run, which never splits).
# usage: test_pieces_known.sh path/to/slewlife   (run from the source folder)
set -u
SL=$(cd "$(dirname "$1")" && pwd -P)/$(basename "$1")
. "$(dirname "$0")/check.sh"
export SOURCE_DATE_EPOCH=1700000000
ROWS=${SLEWLIFE_TEST_ROWS:-90001}
mkdir -p "$T/cases" "$T/standards"
cp standards/catalogue-sample.xml "$T/standards/"
[ "$(grep -c '<raceway ' "$T/standards/catalogue-sample.xml")" -ge 5 ] && ok || bad "the shipped catalogue has no raceways"
# the synthetic cycle's formulas (tests/bench/bench_measured.c write_csv), the phase from k mod 1800
awk -v n="$ROWS" 'BEGIN { pi = 3.14159265358979323846; print "t_s,Fa_N,Fr_N,M_Nm,q1_rad"
  for (k = 0; k < n; k++) { ph = (k % 1800) / 1800 * 2 * pi
    printf "%.2f,%.1f,%.1f,%.1f,%.6f\n", k * 0.01, 1e3 * (90 + 15 * sin(ph) + 3 * sin(7 * ph)),
      1e3 * (8 + 6 * sin(2 * ph + 0.3)), 1e3 * (110 + 80 * sin(ph + 1) + 10 * sin(11 * ph)), 45 * (1 - cos(ph)) * pi / 180 } }' \
  > "$T/cases/looped.csv"
[ "$(sed -n '2p' "$T/cases/looped.csv" | cut -d, -f2-4)" = "$(sed -n '1802p' "$T/cases/looped.csv" | cut -d, -f2-4)" ] && ok ||
  bad "the history's periods are not the same rows"
awk '/<measured / { skip = 1
      print "    <measured file=\"looped.csv\" format=\"csv\" step=\"0.01\">"
      print "      <column quantity=\"t\" name=\"t_s\" unit=\"s\"/>"
      print "      <column quantity=\"Fa\" name=\"Fa_N\" unit=\"N\"/>"
      print "      <column quantity=\"Fr\" name=\"Fr_N\" unit=\"N\"/>"
      print "      <column quantity=\"M\" name=\"M_Nm\" unit=\"N·m\"/>"
      print "      <column quantity=\"q1\" name=\"q1_rad\" unit=\"rad\"/>"
      print "    </measured>"; next }
    skip && /<\/measured>/ { skip = 0; next }
    /<use cycle="site-record"/ { print "    <use cycle=\"site-record\" share=\"1\" cycles-per-hour=\"1\"/>"; next }
    !skip' cases/excavator-measured.xml > "$T/cases/looped.xml"
CASE=$(cd "$T/cases" && pwd -P)/looped.xml
cd "$T"
"$SL" run "$CASE" -o out/r.pdf -q; [ $? -le 1 ] && ok || bad "the one run failed"
mv out ref # (the outputs list their own paths: each run writes out/)
grep -q '"raceway_pressure"' ref/r.json && ok || bad "the one run has no raceway check"
grep -q "element-load life on a long cycle ($(( (ROWS + 4095) / 4096 )) samples a time bucket)" ref/r.json && ok ||
  bad "the one run's raceway pass does not go by time bucket"
# every governing and truncation point of the cycle at t < 18 s: the first period
times=$(grep -o "\"source\": \"cycle 'site-record' / measured, t = [0-9.]* s\"" ref/r.json | sed 's/.*t = \([0-9.]*\) s"/\1/')
[ -n "$times" ] && ok || bad "the one run names no governing sample"
for t in $times; do
  awk -v t="$t" 'BEGIN { exit !(t < 18) }' && ok || bad "a governing point at t = $t s, after the first period"
done
for N in 1 2 7; do
  mkdir -p "s$N"
  for i in $(seq 1 "$N"); do
    "$SL" run "$CASE" -q --state="s$N/$i.state" --piece="$i/$N" -o "s$N.out/r.pdf"; [ $? -le 1 ] && ok ||
      bad "piece $i/$N failed"
  done
  rm -rf "s$N.out"
  "$SL" merge -q $(ls "s$N"/*.state | sort -r) -o out/r.pdf; [ $? -le 1 ] && ok || bad "$N pieces: merge failed"
  diff -r ref out >&2 && ok || bad "$N pieces: the merged outputs differ from the one run"
  rm -rf out
done
check_report test_pieces_known
