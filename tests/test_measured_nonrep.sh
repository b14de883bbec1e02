#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_measured_nonrep.sh — measured_h5gen --synthetic-nonrep, the bench's non-repeating history
# (tests/bench/bench_measured.c measured_nonrep_1e7): read back through the program's own reader
# (`slewlife loads` of a case on the file), no working load (Fa, Fr, M) may repeat, while the
# plain --synthetic cycle repeats every 1800 samples (18 s at 0.01 s: the check can fail); and the
# noise's size is the record's: the standard deviation of the step of Fa, Fr and M from one
# sample to the next lies within a factor 2 of that of cases/excavator-measured.csv (measured
# here on that file; there 0.65 kN, 0.30 kN, 2.5 kN m).
# usage: test_measured_nonrep.sh path/to/slewlife path/to/measured_h5gen   (from the source folder)
set -u
SL=$1
GEN=$2
. "$(dirname "$0")/check.sh"
N=7200 # four cycles
case_on() { # the reference case with its history replaced by the HDF5 file $1
  awk -v f="$1" '/<measured / { skip = 1
      print "    <measured file=\"" f "\" format=\"hdf5\" step=\"0.01\">"
      print "      <column quantity=\"t\" name=\"t\"/><column quantity=\"Fa\" name=\"Fa\"/>"
      print "      <column quantity=\"Fr\" name=\"Fr\"/><column quantity=\"M\" name=\"M\"/>"
      print "      <column quantity=\"q1\" name=\"q1\"/>"
      print "    </measured>"; next }
    skip && /<\/measured>/ { skip = 0; next }
    skip { next }
    { sub("\"../standards/", "\"" ENVIRON["PWD"] "/standards/"); print }' cases/excavator-measured.xml
}
# bad input first: a mode without its sample count is refused
"$GEN" "$T/x.h5" --synthetic-nonrep 2>"$T/err"; [ $? -ne 0 ] && ok || bad "--synthetic-nonrep without N accepted"
for mode in synthetic synthetic-nonrep; do
  "$GEN" "$T/$mode.h5" --$mode $N 0.01 2>"$T/err" && ok || { bad "measured_h5gen --$mode failed"; cat "$T/err" >&2; }
  case_on "$T/$mode.h5" > "$T/$mode.xml"
  "$SL" loads "$T/$mode.xml" -o "$T/$mode.csv" 2>"$T/err" && ok || { bad "loads of --$mode failed"; cat "$T/err" >&2; }
  [ "$(awk 'END { print NR - 1 }' "$T/$mode.csv")" = $N ] && ok || bad "--$mode: not $N samples read back"
done
# the loads, Fa Fr M (the last three columns of `loads`), counted once each
distinct() { awk -F, 'NR > 1 { print $(NF-2) "," $(NF-1) "," $NF }' "$1" | sort -u | wc -l; }
[ "$(distinct "$T/synthetic.csv")" -le 1800 ] && ok || bad "the repeating cycle has more than 1800 loads"
[ "$(distinct "$T/synthetic-nonrep.csv")" = $N ] && ok || bad "a load of the non-repeating history repeats"
# the step standard deviations, kN and kN m: of the record (columns Fa_kN, Fr_kN, M_kNm) and of
# the non-repeating history (N and N m)
step_sd() { # file, first data line, scale, then the columns
  awk -F, -v first="$2" -v s="$3" -v c1="$4" -v c2="$5" -v c3="$6" 'NR >= first && !/^#/ {
      v[1] = $c1 / s; v[2] = $c2 / s; v[3] = $c3 / s
      if (n++) for (j = 1; j <= 3; j++) { d = v[j] - p[j]; q[j] += d * d }
      for (j = 1; j <= 3; j++) p[j] = v[j] }
    END { printf "%.4f %.4f %.4f\n", sqrt(q[1] / (n - 1)), sqrt(q[2] / (n - 1)), sqrt(q[3] / (n - 1)) }' "$1"
}
REC=$(step_sd cases/excavator-measured.csv 4 1 2 3 4)
NF_=$(head -1 "$T/synthetic-nonrep.csv" | awk -F, '{ print NF }')
GENSD=$(step_sd "$T/synthetic-nonrep.csv" 2 1000 $((NF_ - 2)) $((NF_ - 1)) $NF_)
echo "step sd (Fa kN, Fr kN, M kN m): record $REC, non-repeating history $GENSD"
echo "$REC $GENSD" | awk '{ for (j = 1; j <= 3; j++) if (!($(j + 3) > 0.5 * $j && $(j + 3) < 2 * $j)) exit 1 }' && ok ||
  bad "the non-repeating history's noise is not the record's size (record $REC, history $GENSD)"
check_report measured_nonrep
