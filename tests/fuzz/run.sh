#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# run.sh — a bounded libFuzzer run of each target with its seed corpus (the reference cases
# and the bad-input corpus); fails on any crash, leak, timeout or out-of-memory finding.
# usage: run.sh BUILD_DIR SECONDS [SEED]   (from the source folder; ctest's "fuzz" label runs it)
# A run is bounded by a number of inputs, about SECONDS of this 2-core machine when idle, and
# seeded (SEED, default 1): the same inputs every time, whatever the load, so that CI's run is
# the one run here before landing.  SEED 0 takes libFuzzer's random seed (exploration: give it
# more seconds); 5 × SECONDS of wall clock cap a target on a loaded machine.
set -u
B=$(cd "$1" && pwd)
S=${2:-60}
SEED=${3:-1}
T=$(mktemp -d)
SUPP=$(pwd)/tests/lsan.supp   # the font caches of fontconfig and pango (the report is drawn)
trap 'rm -rf "$T"' EXIT
mkdir -p "$T/xml" "$T/csv"
cp cases/*.xml tests/bad-input/*.xml tests/fuzz/seeds/*.xml "$T/xml/"
cp tests/bad-input/*.csv "$T/csv/"
printf 't,M\n0,1\n1,-2\n2,3\n3,-1\n' > "$T/csv/loads.csv"
printf '%s\n' -2 1 -3 5 -1 3 -4 4 -2 > "$T/csv/astm.csv"
# ring-downs: every sample a reversal, each range smaller, then one impact that closes more
# than 1,024 cycles at once (under -max_len: short integers).  The first byte picks the
# options in fuzz_series.c: '#' and 'M' ask for column M, '2' and '4' take the first column.
ring() { awk -v N="$1" -v H="$2" -v S="$3" 'BEGIN { if (H != "") printf "%s", H;
  for (k = 0; k < N; k++) print (k % 2 ? -(N - k) : N - k); print S * 3 * N }'; }
ring 2500 "" 1 > "$T/csv/ringdown-up.csv"
ring 4100 "" -1 > "$T/csv/ringdown-down.csv"
ring 3000 "M\n" 1 > "$T/csv/ringdown-header.csv"
ring 3000 "# ring-down\nM\n" -1 > "$T/csv/ringdown-comment.csv"
awk 'BEGIN { N = 2100; print "# two columns"; print "t,M"; for (k = 0; k < N; k++) print k "," (k % 2 ? -(N - k) : N - k) ".5"; print N ",1e4" }' \
  > "$T/csv/ringdown-two-columns.csv"
# the state reader's case: the working-cycle case at a coarse step (37 samples) with one
# candidate of the sample catalogue, without its <raceway> (a state holds none); its seed: a
# valid state of the whole case, written by the target itself
mkdir -p "$T/state" "$T/sc/cases" "$T/sc/standards"
sed 's/<cycle name="truck-loading" step="0.01">/<cycle name="truck-loading" step="0.5">/' \
  cases/excavator-working-cycle.xml > "$T/sc/cases/small.xml"
awk '/<bearing name="/ { keep = ($0 ~ /name="SL4P-1120"/) } keep || !/^  <bearing|^    <|^  <\/bearing>/ { print }
     /<\/bearing>/ { keep = 0 }' standards/catalogue-sample.xml | sed '/<raceway /d' > "$T/sc/standards/catalogue-sample.xml"
export SLEWLIFE_FUZZ_CASE="$T/sc/cases/small.xml"
(cd "$T" && TMPDIR=$T SLEWLIFE_FUZZ_STATE_SEED="$T/state/seed.state" LSAN_OPTIONS=suppressions=$SUPP \
   "$B/fuzz_state" -runs=0 "$T/state" > "$T/state-seed.log" 2>&1) || { echo "fuzz_state: no seed" >&2; tail -20 "$T/state-seed.log" >&2; exit 1; }
# the HDF5 reader's seeds, written by measured_h5gen: the bench's synthetic history (its units in
# the datasets' attributes, t float64, the rest float32), the same columns from a CSV as float64
# and float32, the stored ways the reader refuses (chunks never written, storage never
# allocated) and the other stored forms below
mkdir -p "$T/h5"
"$B/measured_h5gen" "$T/h5/synthetic.h5" --synthetic 60 0.01 > /dev/null
awk 'BEGIN { print "t,Fa,Fr,M,q1"; for (k = 0; k < 40; k++) printf "%.2f,%g,%g,%g,%g\n", k * 0.01, 100 + k, 20 - k / 4, 300 * sin(k / 5), 9 * k }' \
  > "$T/h5/small.csv"
"$B/measured_h5gen" "$T/h5/small.h5" "$T/h5/small.csv" t:s Fa:kN:f32 Fr:kN M:kN·m:f32 q1:deg > /dev/null
awk 'BEGIN { print "t,Fa,Fr,M,q1"; for (k = 0; k < 1100; k++) printf "%.2f,%g,%g,%g,%g\n", k * 0.01, 100, 20, 300 * sin(k / 5), k }' \
  > "$T/h5/long.csv" # chunks of 512: more than two
"$B/measured_h5gen" "$T/h5/unwritten.h5" --hole M=unwritten "$T/h5/long.csv" t:s Fa:kN Fr:kN M:kN·m q1:deg > /dev/null
"$B/measured_h5gen" "$T/h5/empty.h5" --hole Fa=empty "$T/h5/small.csv" t:s Fa:kN Fr:kN M:kN·m q1:deg > /dev/null
# and the other stored forms of test_measured_hdf5.sh (its one chunk of 8 MiB aside: too long a
# seed): big-endian float64, big-endian integers, the compact layout, a
# fill value (all read), a column one sample short, of two dimensions, a scalar, through a filter
# the library lacks (all refused)
for kind in be int fill short 2d scalar nofilter compact; do
  "$B/measured_h5gen" "$T/h5/$kind.h5" --hole "M=$kind" "$T/h5/long.csv" t:s Fa:kN Fr:kN M:kN·m q1:deg > /dev/null
done
rm -f "$T/h5/small.csv" "$T/h5/long.csv"
cp tests/fuzz/seeds/hdf5-libhdf5-segv.h5 "$T/h5/" # a file that crashed libhdf5 itself: refused since (measured_hdf5.c)
[ "$(ls "$T/h5" | wc -l)" = 13 ] || { echo "fuzz_hdf5: the seeds were not written" >&2; exit 1; }
status=0
for target in dutycycle:xml series:csv run:xml state:state hdf5:h5; do
  name=${target%%:*}
  corpus=$T/${target#*:}
  case $name in # inputs a minute, measured on this machine idle (CI's log of 2026-12-24)
    dutycycle) per_minute=200000 ;; series) per_minute=60000 ;; run) per_minute=40000 ;;
    state) per_minute=9000 ;; hdf5) per_minute=1600 ;;
  esac # hdf5: 4000 before its reader forked a child a source (three an input): 15 against 38 inputs a second loaded
  runs=$((per_minute * S / 60))
  echo "fuzz_$name: $runs inputs (about $S s), seed $SEED"
  len=65536
  [ "$name" = state ] && len=262144 # a state of the small case is some 59 kB (version 3; 850 kB in version 2)
  leaks=1 null=0
  [ "$name" = hdf5 ] && len=2097152  # the synthetic seed: 1.6 MB (its chunks of 65536 samples)
  # libhdf5 runs in the reader's child process only (measured_hdf5.c), which ends by _exit (no
  # leak check) or is killed: its own leaks (1.10.8 keeps 424 bytes after some hundreds of damaged
  # files) are not the target's, and leaks are looked for in the target's process.  A damaged
  # header makes libhdf5 ask malloc for 2^60 bytes (H5C_protect), and the child's memory limit
  # fails large ones: glibc returns NULL and the library fails the read; ASan aborts the child
  # (a refusal too, but a report in the log) unless told to return NULL as glibc does
  [ "$name" = hdf5 ] && null=1
  asan=${ASAN_OPTIONS:-}${ASAN_OPTIONS:+:}allocator_may_return_null=$null:detect_leaks=$leaks
  # -timeout: an input that takes 30 s is a hang (a whole run with its report takes some seconds
  # under ASan on a loaded machine: a shorter limit would find the load, not a defect)
  (cd "$T" && TMPDIR=$T ASAN_OPTIONS=$asan LSAN_OPTIONS=suppressions=$SUPP "$B/fuzz_$name" -seed="$SEED" -runs="$runs" -max_total_time=$((5 * S)) -max_len="$len" -timeout=30 -detect_leaks="$leaks" \
     -rss_limit_mb=2048 -print_final_stats=1 "$corpus" > "$T/$name.log" 2>&1) || {
    status=1
    echo "fuzz_$name: FINDING" >&2
    tail -40 "$T/$name.log" >&2
    # keep the finding: the temporary folder goes at exit; print the input too (CI logs)
    mkdir -p "$B/fuzz-findings"
    for f in "$T"/crash-* "$T"/leak-* "$T"/timeout-* "$T"/oom-*; do
      [ -f "$f" ] || continue
      cp "$f" "$B/fuzz-findings/$name-${f##*/}"
      echo "fuzz_$name: kept $B/fuzz-findings/$name-${f##*/}; its first 4000 bytes:" >&2
      head -c 4000 "$f" >&2; echo >&2
    done
  }
  grep -E "stat::number_of_executed_units|Done" "$T/$name.log" | tail -2
done
exit $status
