#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_merge.sh — the map/merge recipe with GNU parallel: the pieces of a case's cycle run as
# separate `slewlife run --state --piece=I/N` processes, two at a time (parallel -j 2), and
# `slewlife merge` of their states must give the outputs of one `slewlife run` of the whole
# case byte for byte (JSON, CSVs and the PDF, with SOURCE_DATE_EPOCH; the reference is that
# one run, which never splits), for 1, 2, 7 and 64 pieces, of a computed cycle and of a measured
# one (CSV, and HDF5 when measured_h5gen is given: each piece reads only its own rows); then the
# refusals (a gap, an overlap, a case changed since the pieces ran) and usage errors.  Skips
# (77) without GNU parallel.
# The test is in five parts, each its own ctest (merge_computed, merge_measured, merge_raceways,
# merge_roller, merge_bucketed: ctest -j 2 runs them side by side), each from its own scratch copy;
# without PART, all five one after the other.
# usage: test_merge.sh path/to/slewlife [path/to/measured_h5gen [PART]]   (run from the source folder)
set -u
SL=$1
H5GEN=${2:-}
PART=${3:-all}
# the piece counts; the sanitizer build gives "1 7" (SLEWLIFE_TEST_PIECES: ASan finds the same
# memory errors in 7 pieces as in 2 and 64, and the release build proves 2 and 64 byte for byte;
# the refusals below make the 2 pieces they use themselves)
PIECES=${SLEWLIFE_TEST_PIECES:-1 2 7 64}
if ! parallel --version 2>/dev/null | grep -q "GNU parallel"; then
  echo "test_merge: GNU parallel is not installed (Debian package parallel): skipped"
  exit 77
fi
. "$(dirname "$0")/check.sh"
expect_status() { # expected-status description command...
  want=$1; what=$2; shift 2
  "$@" >"$T/out.txt" 2>"$T/err"; got=$?
  if [ "$got" = "$want" ]; then ok; else bad "$what: exit $got, expected $want"; cat "$T/err" >&2; fi
}
run_pieces() { # CASE DIR N: the N pieces' states into DIR, two processes at a time (1/1 is the whole
  # case: it writes its outputs too, and ends 1 for "not verified")
  mkdir -p "$2"
  if [ "$3" = 1 ]; then
    "$SL" run "$1" -q --state="$2/1.state" --piece=1/1 -o "$2.out/r.pdf"; rc=$?; rm -rf "$2.out"; [ $rc -le 1 ]
  else
    parallel --will-cite -j 2 --halt now,fail=1 "$SL" run "$1" -q --state="$2/{}.state" --piece="{}/$3" ::: $(seq 1 "$3")
  fi
}
OLDPWD_ROOT=$(pwd)
mkdir -p "$T/w/cases" "$T/w/standards"
cp cases/excavator-working-cycle.xml "$T/w/cases/"
# without the raceways (the raceway pass of the fine measured history below goes by time bucket,
# which a state refuses; the shipped catalogue's cases are split at the end): without them no
# candidate can be verified (raceway truncation and case depth): the runs and merges end "not
# verified", exit 1, and write every output
sed '/<raceway /d' standards/catalogue-sample.xml > "$T/w/standards/catalogue-sample.xml"
cd "$T/w"
CASE=$(pwd -P)/cases/excavator-working-cycle.xml   # as the states record it (absolute)
export SOURCE_DATE_EPOCH=1700000000

FINE_STEP=0.0002 # s: the fine case's step (the working cycle's 0.01 / 50: 90001 samples)
FINE_LINES=65537 # its history's lines are more than this: longer than a read (65536 rows and the header)
make_fine() { # the fine case cases/fine.xml at FINE_STEP and its loads cases/history.csv (the measured history below)
  sed "s/<cycle name=\"truck-loading\" step=\"0.01\">/<cycle name=\"truck-loading\" step=\"$FINE_STEP\">/" "$CASE" > cases/fine.xml
  "$SL" loads cases/fine.xml -o cases/history.csv && ok || bad "loads of the fine case failed"
  [ "$(grep -c . cases/history.csv)" -gt "$FINE_LINES" ] && ok || bad "the fine history is not longer than $FINE_LINES lines"
}
measured_case() { # FILE FORMAT OUT.xml (its step FINE_STEP)
  awk -v file="$1" -v format="$2" -v step="$FINE_STEP" '
    /<cycle name="truck-loading"/ { skip = 1
      print "  <cycle name=\"truck-loading\">"
      print "    <measured file=\"" file "\" format=\"" format "\" step=\"" step "\">"
      print "      <column quantity=\"t\" name=\"t_s\" unit=\"s\"/>"
      print "      <column quantity=\"Fa\" name=\"Fa_N\" unit=\"N\"/>"
      print "      <column quantity=\"Fr\" name=\"Fr_N\" unit=\"N\"/>"
      print "      <column quantity=\"M\" name=\"M_Nm\" unit=\"N·m\"/>"
      print "      <column quantity=\"q1\" name=\"q1_rad\" unit=\"rad\"/>"
      print "    </measured>"
      print "  </cycle>" }
    skip && /<\/cycle>/ { skip = 0; next }
    !skip' "$CASE" > "$3"
}
measured_pieces() { # CASE REF-DIR LABEL: 1, 2, 7 and 64 pieces merge into the one run (states kept in LABEL-N/)
  for N in $PIECES; do
    run_pieces "$1" "$3-$N" "$N" && ok || bad "$3, $N pieces: a piece failed under parallel"
    "$SL" merge -q "$3-$N"/*.state -o out/r.pdf; [ $? -le 1 ] && ok || bad "$3, $N pieces: merge failed"
    diff -r "$2" out >&2 && ok || bad "$3, $N pieces: the merged outputs differ from the one run"
    rm -rf out
  done
}

reverse_pieces() { # CASE REF-DIR DIR LABEL N...: each N pieces under parallel into DIR-N/, merged in
  # reverse order, give REF-DIR's outputs byte for byte
  rp_case=$1; rp_ref=$2; rp_dir=$3; rp_label=$4; shift 4
  for N in "$@"; do
    run_pieces "$rp_case" "$rp_dir-$N" "$N" && ok || bad "$rp_label, $N pieces: a piece failed under parallel"
    "$SL" merge -q $(ls "$rp_dir-$N"/*.state | sort -r) -o out/r.pdf; [ $? -le 1 ] && ok ||
      bad "$rp_label, $N pieces: merge failed"
    diff -r "$rp_ref" out >&2 && ok || bad "$rp_label, $N pieces: the merged outputs differ from the one run"
    rm -rf out
  done
}
one_run() { # CASE REF-DIR LABEL KEY: the one run of CASE, its JSON holding "KEY", its outputs kept as REF-DIR
  "$SL" run "$1" -o out/r.pdf -q; [ $? -le 1 ] && ok || bad "$3: the one run failed"
  grep -q "\"$4\"" out/r.json && ok || bad "$3: the one run has no $4"
  rm -rf "$2"; mv out "$2"
}

part_computed() {
  # the reference: one run of the whole case, its outputs under out/ kept as ref/
  "$SL" run "$CASE" -o out/r.pdf -q; [ $? -le 1 ] && ok || bad "the reference run failed"
  mv out ref

  # run --state of the whole case: the same outputs, and a state
  "$SL" run "$CASE" -o out/r.pdf -q --state=whole.state; [ $? -le 1 ] && ok || bad "run --state failed"
  [ -s whole.state ] && ok || bad "run --state wrote no state"
  diff -r -I '"whole.state",' ref out >&2 && ok || bad "run --state changed the outputs (the state aside: an output of the run, listed in its JSON)"
  rm -rf out
  "$SL" merge -q whole.state -o out/r.pdf; [ $? -le 1 ] && ok || bad "merge of the whole case's state failed"
  diff -r ref out >&2 && ok || bad "the merge of the whole case's state differs from the one run"
  rm -rf out
  # the state records the case's absolute path: merge names it relative to the working folder
  # below which it lies (cases/...), and as recorded from elsewhere; the same file is read
  "$SL" merge whole.state -o out/r.pdf > "$T/verdict" 2>&1; [ $? -le 1 ] && ok || bad "merge (verdict) failed"
  head -1 "$T/verdict" | grep -q "^cases/excavator-working-cycle.xml: report out/r.pdf" && ok ||
    { bad "merge does not name the case relative to the working folder"; head -1 "$T/verdict" >&2; }
  (mkdir -p "$T/else" && cd "$T/else" && "$SL" merge "$T/w/whole.state" -o r.pdf) > "$T/verdict" 2>&1
  head -1 "$T/verdict" | grep -q "^$CASE: report r.pdf" && ok ||
    { bad "merge from another folder does not name the case as recorded"; head -1 "$T/verdict" >&2; }
  rm -rf out "$T/else"

  # map with GNU parallel on 2 cores, merge, compare (the states given in reverse order)
  for N in $PIECES; do
    run_pieces "$CASE" "s$N" "$N" && ok || bad "$N pieces: a piece failed under parallel"
    [ "$(ls "s$N" | wc -l)" = "$N" ] && ok || bad "$N pieces: $(ls "s$N" | wc -l) states"
    "$SL" merge -q $(ls "s$N"/*.state | sort -r) -o out/r.pdf; [ $? -le 1 ] && ok || bad "$N pieces: merge failed"
    diff -r ref out >&2 && ok || bad "$N pieces: the merged outputs differ from the one run"
    rm -rf out
  done

  # states are byte-reproducible (version 5 writes fields, never records: no heap or stack address
  # inside): the same piece run again writes the same bytes, and the whole case's state too
  "$SL" run "$CASE" -q --state=again.state --piece=3/7 && cmp again.state s7/3.state >&2 && ok \
    || bad "two runs of piece 3/7 wrote different states"
  "$SL" run "$CASE" -q --state=again.state -o again/r.pdf; [ $? -le 1 ] && cmp again.state whole.state >&2 && ok \
    || bad "two runs of the whole case wrote different states"
  rm -rf again again.state

  # a piece without samples (piece 1 of 4000 of the cycle's 1801 samples) adds nothing, given
  # before the whole case's state or after it (the merge refused it after as an overlap)
  "$SL" run "$CASE" -q --state=empty.state --piece=1/4000 && ok || bad "an empty piece did not run"
  for order in "empty.state whole.state" "whole.state empty.state"; do
    "$SL" merge -q $order -o out/r.pdf; [ $? -le 1 ] && ok || bad "merge $order failed"
    diff -r ref out >&2 && ok || bad "merge $order differs from the one run"
    rm -rf out
  done

  # both rings bolted (issue 23): every candidate of the catalogue with a second circle of 10.9 M16
  # on the inner ring (Db = Dpw - 110 mm), whose most loaded bolt and rainflow stream are the
  # second of each sample; the state holds that stream, so 7 pieces merge into the one run byte
  # for byte, and the JSON carries the second circle's checks (ids _inner) and figures
  awk '/<bearing / { match($0, /pitch-diameter="[0-9.]+"/); d = substr($0, RSTART + 16, RLENGTH - 17) }
       { print }
       /<bolts / { printf "    <bolts ring=\"inner\" count=\"32\" circle-diameter=\"%g\" stress-area=\"157\" property-class=\"10.9\" load-factor=\"0.3\" unit=\"mm\" area-unit=\"mm²\"/>\n", d - 110 }' \
    standards/catalogue-sample.xml > standards/catalogue-ring2.xml
  sed 's|catalogue-sample.xml|catalogue-ring2.xml|' "$CASE" > cases/ring2.xml
  RCASE=$(pwd -P)/cases/ring2.xml
  [ "$(grep -c 'ring="inner"' standards/catalogue-ring2.xml)" -ge 5 ] && ok || bad "the two-circle catalogue was not made"
  "$SL" run "$RCASE" -o out/r.pdf -q; [ $? -le 1 ] && ok || bad "the two-circle case's one run failed"
  grep -q '"bolt_slip_inner"' out/r.json && grep -q '"bolts_second": {"ring": "inner"' out/r.json && ok \
    || bad "the two-circle JSON lacks the inner circle's checks or figures"
  # against the schema with the raceways given (without them raceway_case_depth's not-verified unit is
  # '1', not the schema's 'm': an older fault, not of the bolts)
  awk '/<bearing / { match($0, /pitch-diameter="[0-9.]+"/); d = substr($0, RSTART + 16, RLENGTH - 17) }
       { print }
       /<bolts / { printf "    <bolts ring=\"inner\" count=\"32\" circle-diameter=\"%g\" stress-area=\"157\" property-class=\"10.9\" load-factor=\"0.3\" unit=\"mm\" area-unit=\"mm²\"/>\n", d - 110 }' \
    "$OLDPWD_ROOT/standards/catalogue-sample.xml" > standards/catalogue-ring2r.xml
  sed 's|catalogue-sample.xml|catalogue-ring2r.xml|' "$CASE" > cases/ring2r.xml
  "$SL" run cases/ring2r.xml -o outr/r.pdf -q; [ $? -le 1 ] && ok || bad "the two-circle case with raceways failed"
  PYS=/usr/bin/python3; [ -x "$PYS" ] || PYS=python3
  "$PYS" "$OLDPWD_ROOT/tests/validate_results.py" "$OLDPWD_ROOT/standards/results.schema.json" outr/r.json >/dev/null \
    && ok || bad "the two-circle JSON against the schema"
  grep -q '"bolt_slip_inner"' outr/r.json && ok || bad "the two-circle JSON (raceways) lacks the inner circle's slip"
  rm -rf outr
  mv out rref
  mkdir -p rs
  parallel --will-cite -j 2 --halt now,fail=1 "$SL" run "$RCASE" -q --state="rs/{}.state" --piece="{}/7" \
    ::: $(seq 1 7) && ok || bad "two circles: a piece failed under parallel"
  "$SL" merge -q rs/*.state -o out/r.pdf; [ $? -le 1 ] && ok || bad "two circles: merge failed"
  diff -r rref out >&2 && ok || bad "two circles: the merged outputs differ from the one run"
  rm -rf out

  # merge -o a device or '-' writes the PDF alone there, as run does: nothing beside it (it wrote
  # the JSON and ten CSVs beside a device; '-' was refused)
  mkdir -p "$T/dev"
  ln -s /dev/null "$T/dev/null.pdf"
  "$SL" merge -q whole.state -o "$T/dev/null.pdf"; [ $? -le 1 ] && ok || bad "merge -o a device failed"
  [ "$(ls "$T/dev")" = null.pdf ] && ok || bad "merge -o a device wrote beside it: $(ls "$T/dev" | tr '\n' ' ')"
  (mkdir -p "$T/stdout" && cd "$T/stdout" && "$SL" merge -q "$T/w/whole.state" -o - > "$T/merged.pdf"); [ $? -le 1 ] && ok ||
    bad "merge -o - failed"
  [ "$(head -c 5 "$T/merged.pdf")" = "%PDF-" ] && ok || bad "merge -o - wrote no PDF to stdout"
  [ -z "$(ls "$T/stdout")" ] && ok || bad "merge -o - wrote files: $(ls "$T/stdout" | tr '\n' ' ')"


  # a fleet of two machines: machine a runs the working cycle 1200 h, machine b the same
  # cycle sampled at 0.005 s 1800 h; each computes its own cycle of the fleet case (shares 0.5
  # and 0.5, which the merge replaces), and the merge must equal the one run of the case with
  # the shares 0.4 and 0.6 (= 1200/3000 and 1800/3000, correctly rounded either way); the
  # inputs differ in their text, so their names and fingerprints (and the PDF, which prints
  # them) are left out of the comparison
  awk '
    /<cycle name="truck-loading"/ { grab = 1 }
    grab { block = block $0 "\n" }
    { print }
    grab && /<\/cycle>/ { grab = 0; sub(/name="truck-loading" step="0.01"/, "name=\"machine-b\" step=\"0.005\"", block)
                          printf "%s", block }' "$CASE" > cases/two.xml
  use='<use cycle="truck-loading" share="1" cycles-per-hour="150"/>'
  sed "s|$use|<use cycle=\"truck-loading\" share=\"0.5\" cycles-per-hour=\"150\"/><use cycle=\"machine-b\" share=\"0.5\" cycles-per-hour=\"120\"/>|" \
    cases/two.xml > cases/fleet.xml
  sed "s|$use|<use cycle=\"truck-loading\" share=\"0.4\" cycles-per-hour=\"150\"/><use cycle=\"machine-b\" share=\"0.6\" cycles-per-hour=\"120\"/>|" \
    cases/two.xml > cases/one.xml
  grep -q 'machine-b' cases/fleet.xml && grep -q 'share="0.6"' cases/one.xml && ok || bad "the fleet cases were not made"
  "$SL" run cases/one.xml -q -o out/r.pdf; [ -s out/r.json ] && ok || bad "the one run of both cycles failed"
  mv out fref
  parallel --will-cite -j 2 --halt now,fail=1 "$SL" run cases/fleet.xml -q --state=fleet-{1}.state --cycle={2} \
    --machine={1} --hours={3} ::: a b :::+ truck-loading machine-b :::+ 1200 1800 && ok || bad "the fleet's machines failed"
  "$SL" merge -q fleet-a.state fleet-b.state -o out/r.pdf; [ $? -le 1 ] && ok || bad "the fleet merge failed"
  for f in $(cd fref && ls | grep -v '\.pdf$'); do
    grep -v -e '"input' -e 'sha256' "fref/$f" > f1; grep -v -e '"input' -e 'sha256' "out/$f" > f2
    cmp -s f1 f2 && ok || bad "fleet: $f differs from the one run of both cycles"
  done
  # a machine contributes its hours only to the uses its pieces cover (issue 24): a machine whose
  # state covers no cycle the duty uses (machine c, a cycle of the case outside the duty), or a
  # forged state with no pieces (machine M2, 900 h), diluted the duty (the only share became
  # 0.4 x 3000/3900); each is refused, naming the machine
  awk '
    /<cycle name="truck-loading"/ { grab = 1 }
    grab { block = block $0 "\n" }
    { print }
    grab && /<\/cycle>/ { grab = 0; sub(/name="truck-loading"/, "name=\"machine-c\"", block); printf "%s", block }' \
    cases/fleet.xml > cases/fleet3.xml
  grep -c '<cycle name=' cases/fleet3.xml | grep -q 3 && ok || bad "the three-cycle fleet case was not made"
  parallel --will-cite -j 2 --halt now,fail=1 "$SL" run cases/fleet3.xml -q --state=fleet3-{1}.state --cycle={2} \
    --machine={1} --hours={3} ::: a b c :::+ truck-loading machine-b machine-c :::+ 1200 1800 900 && ok ||
    bad "the three-cycle fleet's machines failed"
  expect_status 2 "a machine covering no used cycle" "$SL" merge -q fleet3-a.state fleet3-b.state fleet3-c.state -o out3/r.pdf
  expect_message "a machine covering no used cycle" "machine 'c' covers no cycle the duty uses"
  [ ! -e out3 ] && ok || bad "a merge with a machine covering no used cycle wrote outputs"
  python3 - fleet-b.state forged.state <<'PY' && ok || bad "the forged state was not made"
import hashlib, struct, sys
b = open(sys.argv[1], "rb").read()
o = 16 + 4                                               # the magic and the version (5)
o += 8 + struct.unpack_from("<Q", b, o)[0] + 32          # the case's path and SHA-256
n = struct.unpack_from("<Q", b, o)[0]                    # the machine's name
head = b[:o] + struct.pack("<Q", 2) + b"M2" + struct.pack("<d", 900.0)
o += 8 + n + 8                                           # past the machine and its hours
k = struct.unpack_from("<Q", b, o)[0]                    # the inputs' digests, then the counts
body = head + b[o:o + 8 + k * 72 + 3 * 8] + struct.pack("<Q", 0) + b"END\n"   # no pieces
open(sys.argv[2], "wb").write(body + hashlib.sha256(body).digest())
PY
  expect_status 2 "a forged state with no pieces" "$SL" merge -q fleet-a.state fleet-b.state forged.state -o out4/r.pdf
  expect_message "a forged state with no pieces" "machine 'M2' holds no piece"
  "$SL" run cases/fleet.xml -q --state=nohours.state --cycle=machine-b --machine=c
  expect_status 2 "a fleet machine without hours" "$SL" merge -q fleet-a.state nohours.state -o out2/r.pdf
  expect_message "a fleet machine without hours" "needs each machine's operating hours"
  rm -rf out

  # refusals: a gap, an overlap, a case changed since the pieces ran (exit 2, nothing written)
  # (the 2 pieces made here when the piece counts above had none: the sanitizer build)
  [ -d s2 ] || { run_pieces "$CASE" s2 2 && ok || bad "2 pieces: a piece failed under parallel"; }
  expect_status 2 "a gap" "$SL" merge s7/1.state s7/2.state s7/4.state s7/5.state s7/6.state s7/7.state -o out/r.pdf
  expect_message "a gap" "leave a gap after sample"
  [ ! -e out ] && ok || bad "a refused merge wrote outputs"
  expect_status 2 "an overlap" "$SL" merge s2/1.state s2/2.state s7/7.state -o out/r.pdf
  expect_message "an overlap" "overlap the piece"
  expect_status 2 "a state of another case" "$SL" merge s2/1.state cases/excavator-working-cycle.xml -o out/r.pdf
  expect_message "not a state" "not an analysis state of slewlife"
  cp "$CASE" moved.xml
  sed -i 's/cycles-per-hour="150"/cycles-per-hour="151"/' moved.xml
  expect_status 2 "a changed case" "$SL" merge s2/1.state s2/2.state --case=moved.xml -o out/r.pdf
  expect_message "a changed case" "SHA-256 differs"


  # every output is protected from the case it reads, a whole run's state included (the measured
  # history's protection is in part_measured)
  cp "$CASE" "$T/keep"
  expect_status 2 "--state= the case of a whole run" "$SL" run "$CASE" -q -o "$T/w2/r.pdf" --state="$CASE"
  cmp -s "$CASE" "$T/keep" && ok || bad "a whole run's --state overwrote the case"
  # the state is published with the set: a run that fails after its state was written leaves none
  mkdir -p "$T/dir.pdf"
  "$SL" run "$CASE" -q -o "$T/dir.pdf" --state="$T/failed.state" 2>/dev/null; [ $? -ge 2 ] && ok || bad "a PDF path that is a folder did not fail"
  [ ! -e "$T/failed.state" ] && ok || bad "a failed run left its state behind"
  [ -z "$(ls -A "$T" | grep '^\.slewlife\|\.tmp')" ] && ok || bad "a failed run left a temporary behind"
  # a failed rewrite never removes the previous good state (a file size limit: the output's
  # temporary is removed, the target kept), nor a device it was pointed at
  expect_status 0 "a good state" "$SL" run "$CASE" -q --state="$T/good.state" --piece=1/2
  cp "$T/good.state" "$T/keep"
  (ulimit -f 8; "$SL" run "$CASE" -q --state="$T/good.state" --piece=1/2 2>/dev/null); [ $? -ne 0 ] && ok || bad "a state over the file size limit did not fail"
  cmp -s "$T/good.state" "$T/keep" && ok || bad "a failed rewrite removed or damaged the good state"
  if [ "$(id -u)" = 0 ] && mknod "$T/full" c 1 7 2>/dev/null; then
    "$SL" run "$CASE" -q --state="$T/full" --piece=1/2 2>/dev/null; [ $? -ne 0 ] && ok || bad "a state to /dev/full did not fail"
    [ -c "$T/full" ] && ok || bad "a failed state write removed the device node"
  fi

  # usage errors
  expect_status 2 "--piece without --state" "$SL" run "$CASE" --piece=1/2
  expect_status 2 "an empty --state=" "$SL" run "$CASE" --state= --piece=1/2
  expect_status 2 "a machine name with a newline" "$SL" run "$CASE" --state=x.state --piece=1/2 --machine="$(printf 'a\nb')"
  [ ! -e x.state ] && ok || bad "a refused --machine wrote a state"
  expect_status 2 "--piece=0/3" "$SL" run "$CASE" --state=x.state --piece=0/3
  expect_status 2 "--piece=4/3" "$SL" run "$CASE" --state=x.state --piece=4/3
  expect_status 2 "merge without -o" "$SL" merge s2/1.state
  expect_status 2 "merge without states" "$SL" merge -o out/r.pdf


  # the 22 t maker case (a ring gear: the tooth force collective's times and up-crossings join
  # across the pieces; its gear fails, exit 1 with every output written): 5 pieces, merged
  mkdir -p mk/cases
  cp "$OLDPWD_ROOT/cases/excavator-22t-maker.xml" mk/cases/
  MK=$(pwd -P)/mk/cases/excavator-22t-maker.xml
  expect_status 1 "the 22 t case's reference run" "$SL" run "$MK" -o mk/out/r.pdf -q
  mv mk/out mk/ref
  for i in 1 2 3 4 5; do
    expect_status 0 "the 22 t case's piece $i/5" "$SL" run "$MK" -q --state="mk/$i.state" --piece="$i/5"
  done
  expect_status 1 "the 22 t case's merge" "$SL" merge -q mk/5.state mk/3.state mk/1.state mk/4.state mk/2.state -o mk/out/r.pdf
  diff -r mk/ref mk/out >&2 && ok || bad "the 22 t case's merged pieces differ from the one run"
}

part_measured() {
  # end to end with a measured history: the loads of the working cycle at a fiftieth of its step
  # (several samples a trace bucket, so pieces share buckets; 90001 rows, more than the 65536 of
  # a read, so most pieces start from a row the CSV scan indexed), written by `slewlife loads`,
  # read back as a measured cycle (a CSV, and the same columns as HDF5 datasets, two of them
  # float32); its pieces under parallel merge into the one run of it
  make_fine
  measured_case history.csv csv cases/measured.xml
  MCASE=$(pwd -P)/cases/measured.xml
  "$SL" run "$MCASE" -o out/r.pdf -q; [ $? -le 1 ] && ok || bad "the measured case's one run failed"
  grep -q '"measured"' out/r.json && ok || bad "the measured case's JSON does not say measured"
  mv out mref
  measured_pieces "$MCASE" mref ms
  if [ -n "$H5GEN" ]; then
    "$H5GEN" cases/history.h5 cases/history.csv t_s Fa_N:N:f32 Fr_N M_Nm:N·m:f32 q1_rad && ok || bad "the HDF5 history was not written"
    measured_case history.h5 hdf5 cases/measured-h5.xml
    HCASE=$(pwd -P)/cases/measured-h5.xml
    "$SL" run "$HCASE" -o out/r.pdf -q; [ $? -le 1 ] && ok || bad "the HDF5 measured case's one run failed"
    mv out href
    measured_pieces "$HCASE" href hs
    # a piece opens its HDF5 history light (its rows only, measured.h) and its state holds the
    # SHA-256 of the rows it read: one value changed in piece 3 of 7's rows (row 30000 of 90001:
    # piece 3 is samples 25714 to 38570, 90001 x 2/7 and x 3/7 rounded down, and reads rows 25713 to
    # 38571 for their neighbours) and the merge, which
    # reads those rows of the file as it is now, refuses the piece naming the file and the rows
    cp cases/history.h5 "$T/history.h5.keep"
    awk -F, 'BEGIN { OFS = "," } NR == 1 { for (i = 1; i <= NF; i++) if ($i == "M_Nm") m = i }
             NR == 30002 { $m = 2 * $m + 1 } { print }' cases/history.csv > "$T/changed.csv"
    "$H5GEN" cases/history.h5 "$T/changed.csv" t_s Fa_N:N:f32 Fr_N M_Nm:N·m:f32 q1_rad && ok ||
      bad "the changed HDF5 history was not written"
    expect_status 2 "a piece whose rows changed" "$SL" merge -q hs-7/*.state -o "$T/rows/r.pdf"
    expect_message "a piece whose rows changed" "another measured history than"
    expect_message "a piece whose rows changed" "history.h5"
    expect_message "a piece whose rows changed" "rows 25713 to 38571"
    [ ! -e "$T/rows" ] && ok || bad "a merge of a piece whose rows changed wrote outputs"
    cp "$T/history.h5.keep" cases/history.h5
    "$SL" merge -q hs-7/*.state -o out/r.pdf; [ $? -le 1 ] && ok || bad "the HDF5 pieces do not merge once the file is back"
    rm -rf out href hs-*
  fi
  rm -rf ms-1 ms-2 ms-64
  mv ms-7 ms


  # states are unforgeable and name what they were made from (issue 24): a flipped byte anywhere
  # is "truncated or damaged"; a piece made from another measured history or another catalogue
  # than the file as it is now is refused, naming the file; a FIFO or a device is no state or case
  cp ms/3.state "$T/flip.state"
  size=$(wc -c < "$T/flip.state")
  printf '\377' | dd of="$T/flip.state" bs=1 seek=$((size / 2)) conv=notrunc 2>/dev/null
  expect_status 2 "a state with one flipped byte" "$SL" merge -q ms/1.state ms/2.state "$T/flip.state" ms/4.state \
    ms/5.state ms/6.state ms/7.state -o "$T/flip/r.pdf"
  expect_message "a state with one flipped byte" "truncated or damaged"
  head -c $((size - 7)) ms/3.state > "$T/cut.state"
  expect_status 2 "a cut state" "$SL" merge -q ms/1.state ms/2.state "$T/cut.state" -o "$T/cut/r.pdf"
  cp cases/history.csv "$T/history.keep"
  awk -F, 'BEGIN { OFS = "," } NR == 1 { for (i = 1; i <= NF; i++) if ($i == "M_Nm") m = i; print; next }
           { $m = 3 * $m; print }' "$T/history.keep" > cases/history.csv
  expect_status 0 "a piece of a changed history" "$SL" run "$MCASE" -q --state="$T/m2.state" --piece=2/7
  expect_status 2 "pieces of two histories" "$SL" merge -q ms/1.state "$T/m2.state" ms/3.state ms/4.state ms/5.state \
    ms/6.state ms/7.state -o "$T/m2/r.pdf"
  expect_message "pieces of two histories" "another measured history than"
  # the last row cut off after the pieces ran: piece 1's own rows are unchanged, but its digest
  # holds the file's sample count too: refused, the message naming the count (it named the rows
  # alone, which had not changed)
  sed '$d' "$T/history.keep" > cases/history.csv
  expect_status 2 "a history one row shorter" "$SL" merge -q ms/1.state ms/2.state ms/3.state ms/4.state ms/5.state \
    ms/6.state -o "$T/short/r.pdf"
  expect_message "a history one row shorter" "the SHA-256 of its sample count, "
  cp "$T/history.keep" cases/history.csv
  cp standards/catalogue-sample.xml "$T/catalogue.keep"
  sed -i 's/element-diameter="30"/element-diameter="31"/' standards/catalogue-sample.xml
  expect_status 2 "a state of another catalogue" "$SL" merge -q ms/*.state -o "$T/cat/r.pdf"
  expect_message "a state of another catalogue" "another catalogue than"
  # the catalogue with its raceways back (the states' candidates then have records the pieces never
  # wrote): named as another catalogue too (issue 24's adversarial test: "truncated or damaged")
  cp "$OLDPWD_ROOT/standards/catalogue-sample.xml" standards/catalogue-sample.xml
  expect_status 2 "a state of the catalogue without its raceways" "$SL" merge -q ms/*.state -o "$T/cat2/r.pdf"
  expect_message "a state of the catalogue without its raceways" "another catalogue than"
  cp "$T/catalogue.keep" standards/catalogue-sample.xml
  mkfifo "$T/fifo.state"
  expect_status 2 "merge of a FIFO" timeout 20 "$SL" merge -q "$T/fifo.state" -o "$T/fifo/r.pdf"
  expect_status 2 "merge --case /dev/zero" timeout 20 "$SL" merge -q ms/*.state --case=/dev/zero -o "$T/zero/r.pdf"
  # a regular file beyond a duty cycle's 64 MiB (sparse, 50 GB) named as the case: refused by its size
  # (issue 24's adversarial test: it was hashed without end, 30 s and counting)
  truncate -s 50G "$T/huge.xml"
  expect_status 2 "merge --case a 50 GB file" timeout 20 "$SL" merge -q ms/*.state --case="$T/huge.xml" -o "$T/huge/r.pdf"
  expect_message "merge --case a 50 GB file" "file is larger than the limit for a duty cycle"
  rm -f "$T/huge.xml"
  rm -rf out

  # every file a command reads is protected from every output, the state included (issue 24):
  # --state at the case, the catalogue or the measured history is refused and leaves it intact;
  # loads -o, run --json and distribution -o at the catalogue or the history likewise
  for f in "$CASE" standards/catalogue-sample.xml; do
    cp "$f" "$T/keep"
    expect_status 2 "--state=$(basename "$f")" "$SL" run "$CASE" -q --state="$f" --piece=1/2
    cmp -s "$f" "$T/keep" && ok || bad "--state=$(basename "$f") overwrote it"
  done
  cp cases/history.csv "$T/keep"
  expect_status 2 "--state= the measured history" "$SL" run "$MCASE" -q --state=cases/history.csv --piece=1/2
  expect_status 2 "run --json= the measured history" "$SL" run "$MCASE" -q -o "$T/m/r.pdf" --json=cases/history.csv
  expect_status 2 "loads -o the measured history" "$SL" loads "$MCASE" -o cases/history.csv
  expect_status 2 "loads -o the catalogue" "$SL" loads "$CASE" -o standards/catalogue-sample.xml
  cmp -s cases/history.csv "$T/keep" && ok || bad "an output overwrote the measured history"
}

part_raceways() {
  # the shipped cases with the shipped catalogue, <raceway> on every bearing (issue 24): the raceway
  # pass splits bit for bit (each piece replays the samples before it: its warm-started solves start
  # from the bits of the one run; the life's damage sum goes on from the same partial sum), so 1, 2,
  # 7 and 64 pieces under parallel, merged in reverse order, give the one run's outputs byte for
  # byte (JSON, CSVs, PDF), for the computed working cycle (1801 samples) and the measured case
  mkdir -p rw/cases rw/standards
  cp "$OLDPWD_ROOT/cases/excavator-working-cycle.xml" "$OLDPWD_ROOT/cases/excavator-measured.xml" \
    "$OLDPWD_ROOT/cases/excavator-measured.csv" rw/cases/
  cp "$OLDPWD_ROOT/standards/catalogue-sample.xml" rw/standards/
  [ "$(grep -c '<raceway ' rw/standards/catalogue-sample.xml)" -ge 5 ] && ok || bad "the shipped catalogue has no raceways"
  # 64 pieces of the measured case: of its first working cycle (1801 of its 5401 rows, below), not of
  # the whole history: each piece replays the samples before it, so 64 pieces of the whole history
  # were 22.3 s of this test's 47 s of CPU (release, 2026-12-25) and of the working cycle's 1801
  # samples 6.8 s; the same replay and 63 joins of a measured history
  for name in excavator-working-cycle excavator-measured; do
    RW=$(pwd -P)/rw/cases/$name.xml
    one_run "$RW" "rw/ref-$name" "$name with raceways" raceway_pressure
    if [ $name = excavator-measured ]; then counts=$(echo $PIECES | tr ' ' '\n' | grep -vx 64); else counts=$PIECES; fi
    reverse_pieces "$RW" "rw/ref-$name" "rw/$name" "$name with raceways" $counts
  done
  if echo $PIECES | tr ' ' '\n' | grep -qx 64; then
    head -n 1804 rw/cases/excavator-measured.csv > rw/cases/measured-cycle.csv # its 3 lines of comment and header, 1801 rows
    sed 's|file="excavator-measured.csv"|file="measured-cycle.csv"|' rw/cases/excavator-measured.xml > rw/cases/measured-cycle.xml
    [ "$(grep -c '^[0-9]' rw/cases/measured-cycle.csv)" = 1801 ] && grep -q 'file="measured-cycle.csv"' rw/cases/measured-cycle.xml &&
      ok || bad "the measured case's first cycle was not made"
    RW=$(pwd -P)/rw/cases/measured-cycle.xml
    one_run "$RW" rw/ref-measured-cycle "the measured case's first cycle with raceways" raceway_pressure
    reverse_pieces "$RW" rw/ref-measured-cycle rw/measured-cycle "the measured case's first cycle with raceways" 64
  fi
  # a piece's state with raceways is byte-reproducible too
  "$SL" run "$(pwd -P)/rw/cases/excavator-measured.xml" -q --state=rw/again.state --piece=5/7 &&
    cmp rw/again.state rw/excavator-measured-7/5.state >&2 && ok || bad "two runs of piece 5/7 (raceways) wrote different states"
}

part_roller() {
  # the 40 t roller case (a crossed-roller and a three-row roller <raceway> in its catalogue): the
  # roller pass was refused in pieces; a piece now replays the samples before it (its warm-started
  # solves start from the one run's bits, its damage sum goes on from the same partial sum) and the
  # merge joins the governing sample and the p_max trace, so 1, 2, 7 and 64 pieces under parallel,
  # merged in reverse order, give the one run's outputs byte for byte (no candidate passes: exit 1)
  mkdir -p rw/cases rw/standards
  cp "$OLDPWD_ROOT/cases/excavator-40t-roller.xml" rw/cases/
  cp "$OLDPWD_ROOT/standards/catalogue-sample-roller.xml" rw/standards/
  RL=$(pwd -P)/rw/cases/excavator-40t-roller.xml
  one_run "$RL" rw/ref-roller "the roller case" roller_raceway
  reverse_pieces "$RL" rw/ref-roller rw/roller "the roller case" $PIECES
  # the same case at a tenth of its step (10001 samples, 3 a trace bucket): the roller pass splits on
  # a grid of every 16th bucket instead (roller_pass.h: the warm starts restart at each grid point, the damage
  # summed exactly, the merge adds the step across each join), a piece replays nothing, and 1, 2 and
  # 7 pieces under parallel, merged in reverse order, give the one run's outputs byte for byte
  sed 's/<cycle name="truck-loading" step="0.02">/<cycle name="truck-loading" step="0.002">/' \
    rw/cases/excavator-40t-roller.xml > rw/cases/long-roller.xml
  grep -q 'step="0.002"' rw/cases/long-roller.xml && ok || bad "the long roller case was not made"
  LR=$(pwd -P)/rw/cases/long-roller.xml
  one_run "$LR" rw/ref-long-roller "the long roller case" roller_raceway
  # (1, 2 and 7 pieces; the sanitizer build's SLEWLIFE_TEST_PIECES less 64: 1 and 7)
  reverse_pieces "$LR" rw/ref-long-roller rw/long-roller "the long roller case" \
    $(echo ${SLEWLIFE_TEST_PIECES:-1 2 7} | tr ' ' '\n' | grep -vx 64)
}

part_bucketed() {
  # a long cycle's raceway pass goes by time bucket (more than 2 samples a trace bucket: the fine
  # case's 90001 samples, 22 a bucket): it was refused in pieces (which samples it solves follows the
  # maxima before them).  Its pieces now begin and end on the bucket grid and each solves only its own
  # samples (each bucket's representative and the life's nodes from the solver's own start, a sample
  # left unsolved bounded below the maxima so far, the life's damage summed exactly, the bucket a
  # piece leaves open closed by the merge), so 1, 2, 7 and 64 pieces of the computed cycle and of the
  # same loads measured (CSV), with the shipped catalogue, merged in reverse order, give the one run's
  # outputs byte for byte; the reference is that one run, which never splits.  The sanitizer build
  # (SLEWLIFE_TEST_SHORT=1) takes the cycle at a twentieth of its step instead (36001 samples, 9 a
  # bucket): still more than 2 a bucket, so the same bucketed pass, bucket grid, open bucket and
  # merge (ASan looks at those code paths, not at the count; the release build holds the 90001
  # samples, and part_measured the CSV read past 65536 rows): 90.0 s of CPU against 112.5 under
  # ASan side by side (user + sys, 2026-12-25; the processes' setup, not the samples, is the rest)
  per=22
  if [ "${SLEWLIFE_TEST_SHORT:-}" = 1 ]; then FINE_STEP=0.0005; FINE_LINES=36001; per=9; fi
  make_fine
  mkdir -p rw/cases rw/standards
  cp "$OLDPWD_ROOT/standards/catalogue-sample.xml" rw/standards/
  cp cases/fine.xml rw/cases/fine.xml
  cp cases/history.csv rw/cases/history.csv
  (cd rw && measured_case history.csv csv cases/fine-measured.xml)
  for name in fine fine-measured; do
    RW=$(pwd -P)/rw/cases/$name.xml
    one_run "$RW" "rw/ref-$name" "$name with raceways" raceway_pressure
    grep -q "element-load life on a long cycle ($per samples a time bucket)" "rw/ref-$name/r.json" && ok ||
      bad "$name: the one run's raceway pass does not go by time bucket"
    reverse_pieces "$RW" "rw/ref-$name" "rw/$name" "$name (bucketed raceways)" $PIECES
  done
  # a bucketed piece is byte-reproducible
  "$SL" run "$(pwd -P)/rw/cases/fine.xml" -q --state=rw/again.state --piece=4/7 &&
    cmp rw/again.state rw/fine-7/4.state >&2 && ok || bad "two runs of piece 4/7 (bucketed raceways) wrote different states"
}

case $PART in
  computed|measured|raceways|roller|bucketed) "part_$PART" ;;
  all) part_computed; part_measured; part_raceways; part_roller; part_bucketed ;;
  *) echo "test_merge: unknown part '$PART' (computed, measured, raceways, roller, bucketed or all)" >&2; exit 2 ;;
esac
check_report "test_merge $PART"
