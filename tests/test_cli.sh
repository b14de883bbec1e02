#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_cli.sh — the command-line contract of README: commands, exit statuses, the loads
# CSV columns, the rainflow CSV on the ASTM E1049-85 example, outputs that never overwrite
# an input, and a failed run that leaves an earlier output untouched.
# usage: test_cli.sh path/to/slewlife   (run from the source folder)
set -u
SL=$1
. "$(dirname "$0")/check.sh"
expect_status() { # expected-status description command...
  want=$1; what=$2; shift 2
  "$@" >"$T/out" 2>"$T/err"; got=$?
  if [ "$got" = "$want" ]; then ok; else bad "$what: exit $got, expected $want"; cat "$T/err" >&2; fi
}

expect_status 0 "--help" "$SL" --help
grep -q "usage: slewlife" "$T/out" && ok || bad "--help prints the usage on stdout"
expect_status 0 "--version" "$SL" --version
grep -q "libxml2 .*cairo .*pango" "$T/out" && ok || bad "--version names the libraries"
expect_status 2 "no command" "$SL"
grep -qx "(slewlife --help lists the commands)" "$T/err" && ok || bad "no command: points to the general help"
expect_status 2 "unknown command" "$SL" frobnicate
grep -qx "(slewlife --help lists the commands)" "$T/err" && ok || bad "unknown command: points to the general help"
# a usage error of a command points to that command's own help, which lists its options
expect_status 2 "run --piece without I/N" "$SL" run cases/salinic-digging.xml --state="$T/s.state" --piece=3
grep -qx "(slewlife run --help lists its options)" "$T/err" && ok || bad "run usage error: points to run --help"
expect_status 2 "loads without a case" "$SL" loads
grep -qx "(slewlife loads --help lists its options)" "$T/err" && ok || bad "loads usage error: points to loads --help"
expect_status 2 "rainflow --residue x" "$SL" rainflow --residue x -
grep -qx "(slewlife rainflow --help lists its options)" "$T/err" && ok || bad "rainflow usage error: points to its help"
expect_status 2 "unknown option" "$SL" loads cases/salinic-digging.xml --bogus
expect_status 3 "missing file" "$SL" validate /nonexistent/case.xml
grep -q "^slewlife: /nonexistent/case.xml: error: cannot open" "$T/err" && ok || bad "missing file message"

# loads: exactly the columns of README (NAME_UNIT), one row per sample; numbers in the
# fewest digits that read back (the sample times are short decimals)
expect_status 0 "loads" "$SL" loads cases/salinic-digging.xml -o "$T/loads.csv"
head -1 "$T/loads.csv" | grep -qx "t_s,q1_rad,q2_rad,q3_rad,q4_rad,qd1_rad_s,qd2_rad_s,qd3_rad_s,qd4_rad_s,qdd1_rad_s2,qdd2_rad_s2,qdd3_rad_s2,qdd4_rad_s2,FW_N,lambda1_N,lambda2_N,lambda3_N,lambda4_Nm,lambda5_Nm,Fa_N,Fr_N,M_Nm" \
  && ok || bad "loads header"
[ "$(wc -l < "$T/loads.csv")" = 302 ] && ok || bad "loads: 301 samples + header"
awk -F, 'NR == 31 { exit !($1 == "0.29") }' "$T/loads.csv" && ok || bad "loads: t at sample 29 is written 0.29"
! grep -Eq '(^|,)-0(,|$)|nan|inf' "$T/loads.csv" && ok || bad "loads: a -0, nan or inf in the CSV"
# t = k * 0.01 computed: row 101 is t = 1
awk -F, 'NR == 102 { exit !($1 == 1) }' "$T/loads.csv" && ok || bad "loads: t at sample 100 is 1"
# Fa = -lambda3, Fr = hypot(l1, l2), M = hypot(l4, l5) on every row
awk -F, 'NR > 1 { if ($20 != -$17) bad = 1; d = $21 - sqrt($15*$15 + $16*$16); if (d*d > 1e-12) bad = 1;
                   d = $22 - sqrt($18*$18 + $19*$19); if (d*d > 1e-12) bad = 1 } END { exit bad }' "$T/loads.csv" \
  && ok || bad "loads: Fa, Fr, M columns"
expect_status 0 "loads to stdout" "$SL" loads cases/salinic-digging.xml
cmp -s "$T/out" "$T/loads.csv" && ok || bad "loads: stdout and -o give the same bytes"
expect_status 2 "loads --cycle unknown" "$SL" loads cases/salinic-digging.xml --cycle nope
grep -q "the cycles are: digging" "$T/err" && ok || bad "loads --cycle names the cycles"

# an input is never overwritten
cp cases/salinic-digging.xml "$T/case.xml"
expect_status 2 "loads -o the input" "$SL" loads "$T/case.xml" -o "$T/case.xml"
cmp -s cases/salinic-digging.xml "$T/case.xml" && ok || bad "the input was changed"

# a failed run leaves the earlier output untouched and no temporary file behind
echo "earlier" > "$T/keep.csv"
printf '<dutycycle xmlns="urn:slewlife:dutycycle:1" name="x"><machine/></dutycycle>' > "$T/broken.xml"
expect_status 2 "loads of a broken case" "$SL" loads "$T/broken.xml" -o "$T/keep.csv"
[ "$(cat "$T/keep.csv")" = earlier ] && ok || bad "earlier output was touched"
[ -z "$(ls "$T" | grep tmp)" ] && ok || bad "a temporary file was left behind"

# rainflow: the ASTM E1049-85 example through the CSV contract
printf '%s\n' -2 1 -3 5 -1 3 -4 4 -2 > "$T/astm.csv"
expect_status 0 "rainflow" "$SL" rainflow "$T/astm.csv" -o "$T/cycles.csv"
head -1 "$T/cycles.csv" | grep -qx "from,to,range,mean,count,start,end" && ok || bad "rainflow header"
sort "$T/cycles.csv" > "$T/got"
cat > "$T/want" <<'CSV'
-1,3,4,1,1,4,5
-2,1,3,-0.5,0.5,0,1
-3,5,8,1,0.5,2,3
-4,4,8,0,0.5,6,7
1,-3,4,-1,0.5,1,2
4,-2,6,1,0.5,7,8
5,-4,9,0.5,0.5,3,6
from,to,range,mean,count,start,end
CSV
cmp -s "$T/got" "$T/want" && ok || { bad "rainflow cycles of the ASTM example"; diff "$T/got" "$T/want" >&2; }
grep -q "residue half cycles (ASTM)" "$T/err" && ok || bad "rainflow states the residue policy"
expect_status 0 "rainflow --column on the loads CSV" "$SL" rainflow "$T/loads.csv" --column M_Nm --residue repeat --sn EN1993-1-9:71 --stress-factor 1e-3
grep -q "column 22 'M_Nm'" "$T/err" && ok || bad "rainflow names the column"
grep -q "damage " "$T/err" && ok || bad "rainflow prints the damage"
expect_status 2 "rainflow --residue bogus" "$SL" rainflow "$T/astm.csv" --residue bogus
expect_status 2 "rainflow -o the input" "$SL" rainflow "$T/astm.csv" -o "$T/astm.csv"

# rainflow: a ring-down of 200,000 reversals (every sample one, each range smaller), then an
# impact that closes 99,999 cycles at once (the counter's streaming buffer holds 1,024)
awk 'BEGIN { N = 200000; print "t,M"; for (k = 0; k < N; k++) print k "," (k % 2 ? -(N - k) : N - k); print N "," 3 * N }' > "$T/ringdown.csv"
for m in three-point four-point; do
  expect_status 0 "rainflow --method $m on a ring-down and an impact" "$SL" rainflow "$T/ringdown.csv" --column M --method $m -o "$T/ringdown-cycles.csv"
  [ "$(wc -l < "$T/ringdown-cycles.csv")" = 100002 ] && ok || bad "ring-down ($m): 99,999 full and 2 half cycles and the header"
  grep -q "200001 samples, 200001 reversals, 99999 full and 2 half cycles, largest range 799999$" "$T/err" \
    && ok || bad "ring-down ($m): the counts, and the largest range is the span"
  rm -f "$T/ringdown-cycles.csv"
done
# rainflow refuses what is not a regular file, at once (a FIFO without a writer would block)
mkfifo "$T/fifo.csv"
expect_status 3 "rainflow on a FIFO" timeout 10 "$SL" rainflow "$T/fifo.csv"
grep -q "not a regular file (a FIFO)" "$T/err" && ok || bad "rainflow names the FIFO"
# - is standard input (a pipe), and gives what the file gives
"$SL" rainflow - < "$T/astm.csv" > "$T/stdin-cycles.csv" 2>/dev/null && ok || bad "rainflow - (stdin)"
"$SL" rainflow "$T/astm.csv" -o - > "$T/file-cycles.csv" 2>/dev/null
cmp -s "$T/stdin-cycles.csv" "$T/file-cycles.csv" && ok || bad "rainflow - counts what the file counts"
cat "$T/astm.csv" | "$SL" rainflow - > /dev/null 2>&1 && ok || bad "rainflow - from a pipe"
# without --column a file of several columns is refused (its first column is the time)
expect_status 2 "rainflow without --column on the loads CSV" "$SL" rainflow "$T/loads.csv"
grep -q "name the one to count with --column" "$T/err" && ok || bad "rainflow without --column: the message"
expect_status 2 "rainflow --sn without --stress-factor" "$SL" rainflow "$T/astm.csv" --sn EN1993-1-9:71
grep -q "needs --stress-factor" "$T/err" && ok || bad "--sn without --stress-factor: the message"
expect_status 0 "rainflow --column=M --residue=repeat" "$SL" rainflow --column=M --residue=repeat -- "$T/loads.csv"
expect_status 0 "rainflow --quiet" "$SL" rainflow --quiet "$T/astm.csv" -o "$T/quiet-cycles.csv"
[ ! -s "$T/err" ] && ok || bad "rainflow --quiet printed notes"

# validate and check
expect_status 0 "validate" "$SL" validate cases/salinic-digging.xml
grep -q "valid: 4 bodies, 1 cycle, 301 samples" "$T/out" && ok || bad "validate summary (one cycle: '1 cycle')"
expect_status 0 "check" "$SL" check cases/salinic-digging.xml
# a drifted expected value makes check fail with status 1
cp cases/salinic-digging.xml "$T/drift.xml"
sed 's/^\(at,digging,lambda3,0,\)[^,]*/\1-1/' cases/salinic-digging.expected > "$T/drift.expected"
expect_status 1 "check detects drift" "$SL" check "$T/drift.xml"
grep -q "drift: digging at of lambda3" "$T/err" && ok || bad "check names the drifted value"

grep -q "DRIFT: 1 of" "$T/out" && ok || bad "check counts the drifted values"
grep -q "^check: 1 case, 0 ok, 1 drifted (1 of" "$T/out" && ok || bad "check ends with a summary line (one case: '1 case')"
cp cases/salinic-digging.xml "$T/no-expected.xml"
expect_status 3 "check without an expected file" "$SL" check "$T/no-expected.xml"
grep -q "slewlife check --update" "$T/err" && ok || bad "check names --update when the expected file is missing"
# check --update never overwrites what the case reads: a catalogue or a measured history named
# CASE.expected (issue 24's adversarial test: both were overwritten, exit 0)
mkdir -p "$T/ck/cases" "$T/ck/standards"
sed 's|"../standards/catalogue-sample.xml"|"c.expected"|' cases/excavator-working-cycle.xml > "$T/ck/cases/c.xml"
cp standards/catalogue-sample.xml "$T/ck/cases/c.expected"
expect_status 2 "check --update over the case's catalogue" "$SL" check --update "$T/ck/cases/c.xml"
grep -q "would overwrite the input" "$T/err" && cmp -s standards/catalogue-sample.xml "$T/ck/cases/c.expected" && ok ||
  bad "check --update overwrote the catalogue named CASE.expected"
cp standards/catalogue-sample.xml "$T/ck/standards/"
sed 's|file="excavator-measured.csv"|file="m.expected"|' cases/excavator-measured.xml > "$T/ck/cases/m.xml"
cp cases/excavator-measured.csv "$T/ck/cases/m.expected"
expect_status 2 "check --update over the measured history" "$SL" check --update "$T/ck/cases/m.xml"
cmp -s cases/excavator-measured.csv "$T/ck/cases/m.expected" && ok || bad "check --update overwrote the measured history named CASE.expected"

# the command line's conventions (GNU, clig.dev)
for cmd in run loads rainflow check validate; do
  expect_status 0 "$cmd --help" "$SL" $cmd --help
  grep -q "usage: slewlife $cmd" "$T/out" && ok || bad "$cmd --help prints its usage"
done
expect_status 0 "--help" "$SL" --help
for opt in --output --json --cycle --column --gate --residue --method --sn --stress-factor --ultimate \
           --del-slope --del-cycles --update --quiet --verbose --help; do
  grep -q -- "$opt" "$T/out" && ok || bad "--help does not list $opt"
done
expect_status 2 "run: unknown option" "$SL" run --bogus cases/salinic-digging.xml
grep -q "unknown option '--bogus'" "$T/err" && ok || bad "unknown option: the message"
expect_status 2 "run: -o without a value" "$SL" run cases/salinic-digging.xml -o
grep -q "option '-o' needs a value" "$T/err" && ok || bad "missing value: the message"
expect_status 0 "loads --output=FILE" "$SL" loads --output="$T/eq.csv" cases/salinic-digging.xml
cmp -s "$T/eq.csv" "$T/loads.csv" && ok || bad "--output=FILE writes the same loads"
expect_status 0 "loads --cycle=NAME -o -" "$SL" loads --cycle=digging -o - cases/salinic-digging.xml
cmp -s "$T/out" "$T/loads.csv" && ok || bad "-o - writes the loads to stdout"
cp cases/salinic-digging.xml "$T/-case.xml"
(cd "$T" && "$SL" validate -- -case.xml >/dev/null 2>&1) && ok || bad "-- ends the options (an operand that starts with -)"
expect_status 0 "run -o - (the PDF to stdout)" "$SL" run cases/salinic-digging.xml -o - --json "$T/stdout-run.json"
head -c 5 "$T/out" | grep -q "%PDF-" && ok || bad "run -o -: stdout is not the PDF"
grep -q "report -, results" "$T/err" && ok || bad "run -o -: the summary goes to stderr"
expect_status 0 "run --json - (the JSON to stdout)" "$SL" run cases/salinic-digging.xml -o "$T/j/r.pdf" --json -
python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$T/out" && ok || bad "run --json -: stdout is not the JSON"
[ -s "$T/j/r.pdf" ] && ok || bad "run -o into a missing folder: the folder is created"
expect_status 2 "run -o - --json -" "$SL" run cases/salinic-digging.xml -o - --json -
expect_status 0 "run --quiet" "$SL" run --quiet cases/salinic-digging.xml -o "$T/q.pdf"
[ ! -s "$T/out" ] && ok || bad "--quiet: run printed a summary"
expect_status 0 "run --verbose" "$SL" run --verbose cases/salinic-digging.xml -o "$T/v.pdf"
grep -q "note: .*samples" "$T/err" && ok || bad "--verbose: no note on what was computed"
expect_status 0 "run with stderr not a terminal" "$SL" run cases/salinic-digging.xml -o "$T/p.pdf"
grep -q "samples)\.\.\." "$T/err" && bad "a progress line was written into a file" || ok

# a bearing with less data never wins (issue 23): SL4P-1120 is the smallest that passes every
# check (SL4P-1000's ellipse reaches its edge at 1.45 x the load; its bolts, at the working loads
# of VDI 2230 R12, no longer slip), so with its <raceway> struck out of the catalogue it passes
# every check that can still be made, and SL4P-1250, verified, is chosen all the same; with every
# <raceway> struck out no candidate can be verified: the smallest then passing every check that
# could be made, SL4P-1000, is shown "not verified" (exit 1), SL4P-1120's two raceway checks null
# in the JSON and empty in the CSV, naming the data
mkdir -p "$T/nv/cases" "$T/nv/standards"
cp cases/excavator-working-cycle.xml "$T/nv/cases/"
sed '/name="SL4P-1120"/,/<\/bearing>/{/<raceway /d}' standards/catalogue-sample.xml >"$T/nv/standards/catalogue-sample.xml"
expect_status 0 "one candidate without its raceway" "$SL" run "$T/nv/cases/excavator-working-cycle.xml" -o "$T/nv/a.pdf"
grep -q "bearing SL4P-1250 passes every check" "$T/out" && ok || bad "the verified SL4P-1250 is not chosen over SL4P-1120 without its raceway"
python3 - "$T/nv/a.json" <<'PY' && ok || bad "SL4P-1120 without its raceway: its raceway checks are not 'not verified'"
import json, sys
j = json.load(open(sys.argv[1]))
c = [b for b in j["candidates"] if b["name"] == "SL4P-1120"][0]
nv = {k["id"]: k for k in c["checks"] if k.get("not_verified")}
assert set(nv) == {"raceway_truncation", "raceway_case_depth"}, nv.keys()
assert all(k["pass"] is False and k["value"]["value"] is None for k in nv.values())
assert c["pass"] is True and c["not_verified"] == 2 and j["verdict"] == "pass" and j["chosen_bearing"] == "SL4P-1250"
PY
sed '/<raceway /d' standards/catalogue-sample.xml >"$T/nv/standards/catalogue-sample.xml"
expect_status 1 "no candidate with its raceway" "$SL" run "$T/nv/cases/excavator-working-cycle.xml" -o "$T/nv/b.pdf"
grep -q "bearing SL4P-1000 passes every check that could be made, but is NOT VERIFIED" "$T/out" && ok || bad "not verified: the summary line"
grep -q "raceway truncation (ellipse / edge): not verified: needs the raceway geometry" "$T/out" && ok || bad "not verified: the data to supply"
grep -q '"verdict": "not verified"' "$T/nv/b.json" && ok || bad "not verified: the JSON verdict"
grep -q '^SL4P-1120,raceway_truncation,raceway truncation (ellipse / edge),,,1,,0,' "$T/nv/b-checks.csv" && ok || bad "not verified: the CSV row"
pdftotext "$T/nv/b.pdf" - | grep -q "NOT VERIFIED" && ok || bad "not verified: the report's verdict"

# issue 23's unit traps that are warnings or options (the refusals are tests/bad-input/unit-*.xml):
# a slew encoder in rad declared deg (its range 1.57 "deg" where the case slews 90 deg) is warned
# about on stderr and in the JSON's warnings, naming unit="rad"; the shipped case is not
mkdir -p "$T/meas/cases" "$T/meas/standards"
cp cases/excavator-measured.xml "$T/meas/cases/"
cp standards/catalogue-sample.xml "$T/meas/standards/"
awk -F, 'BEGIN { OFS = "," } /^#/ { print; next } $1 == "time_s" { print; next }
         { $6 = sprintf("%.6f", $6 * 3.14159265358979 / 180); print }' cases/excavator-measured.csv \
  >"$T/meas/cases/excavator-measured.csv"
expect_status 0 "validate a slew in rad declared deg" "$SL" validate "$T/meas/cases/excavator-measured.xml"
grep -q "warning: cycle 'site-record': measured: column 'slew' (q1, the slewing angle, in deg): its range over the file: 1.5708 deg is below 6.28319 deg.*did you mean rad? write unit=\"rad\"" "$T/err" \
  && ok || { bad "a slew in rad declared deg is not warned about"; cat "$T/err" >&2; }
# read so, the ring swings 1.57 deg, below every candidate's critical angle (6.7 ... 8.6 deg): the
# run fails on the small oscillations (issue 23: no longer a pass with a note), and with one
# periodic full rotation a shift stated (duty@full-rotations-per-hour="0.125") it passes them,
# "not verified" all the same (exit 1): the measured history has no slew torque Q1, so the
# bolts' slip (VDI 2230 R12) cannot be made
expect_status 1 "run a slew in rad declared deg" "$SL" run -q "$T/meas/cases/excavator-measured.xml" -o "$T/meas/r.pdf"
grep -q 'its range over the file: 1.5708 deg is below' "$T/meas/r.json" && ok || bad "the slew's warning is not in the JSON"
python3 - "$T/meas/r.json" <<'PY' && ok || bad "the 1.57 deg swing does not fail its small-oscillation check"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["verdict"] == "fail" and j["chosen_bearing"] is None, (j["verdict"], j["chosen_bearing"])
for c in j["candidates"]:
    k = [k for k in c["checks"] if k["id"] == "small_oscillation"][0]
    assert k["pass"] is False and k["limit"]["value"] == 0 and abs(k["value"]["value"] * 3600 - 150) < 1e-6, k
    assert "none permitted without periodic full rotations" in k["basis"], k["basis"]
PY
sed 's/<duty hours-per-year="1500"/<duty full-rotations-per-hour="0.125" hours-per-year="1500"/' \
  "$T/meas/cases/excavator-measured.xml" >"$T/meas/cases/full.xml"
grep -q 'full-rotations-per-hour="0.125"' "$T/meas/cases/full.xml" && ok || bad "the full rotations were not put in"
expect_status 1 "run a 1.57 deg swing with a full rotation a shift" "$SL" run -q "$T/meas/cases/full.xml" -o "$T/meas/f.pdf"
grep -q '"verdict": "not verified"' "$T/meas/f.json" && ok || bad "a 1.57 deg swing with a full rotation a shift: not 'not verified'"
grep -q '0.125 full rotations per hour in the duty spread the grease' "$T/meas/f.json" && ok || bad "the full rotations are not in the JSON"
expect_status 0 "validate the shipped measured case" "$SL" validate cases/excavator-measured.xml
! grep -q "warning" "$T/err" && ok || bad "the shipped measured case is warned about"
# an envelope's --joint in degrees without the deg suffix is refused, naming it; with it, taken
expect_status 2 "envelope --joint in deg read as rad" "$SL" envelope tests/hydraulics-case.xml --joint boom=-40:55:20 \
  -o "$T/env/x"
grep -q "envelope: --joint 'boom=-40:55:20': -40 rad is below -6.28319 rad (a full turn either way; standards/plausibility.csv, TURN); did you mean deg?" "$T/err" \
  && ok || { bad "the envelope's joint in deg is not refused with the unit"; cat "$T/err" >&2; }
[ ! -e "$T/env" ] && ok || bad "a refused envelope left outputs"
expect_status 0 "envelope --joint with deg" "$SL" envelope -q tests/hydraulics-case.xml --joint boom=-40:55:3deg -o "$T/env/y"
# valid inputs at the edge of the range give results (issue 23: they exited 4).  The ring at
# rest (no slewing, a holding load, gravity sideways, no load at all) has no rolling: its life
# is infinite, by ISO 281's definition of a life in revolutions; null in JSON, "no rolling" in
# the report, an empty cell in the CSVs (reports/README.md).  The pure axial duty has M = 0 at
# every sample and a life by hand: Pe = Fa = 10 000 kg x 9.81 m/s2 = 98 100 N (DG03's
# P = 0.75 Fr + |Fa| + 2M/Dpw with Fr = M = 0), L10 = 10^6 (Ca/Pe)^3 revolutions (ISO 281).
PYS=/usr/bin/python3; [ -x "$PYS" ] || PYS=python3
for c in no-slewing static sideways-gravity zero-load pure-axial; do
  # results, whatever the verdict (gravity sideways makes every candidate's bolts slip: exit 1)
  "$SL" run -q tests/valid-input/$c.xml -o "$T/valid/$c.pdf"; [ $? -le 1 ] && ok || bad "run of the valid $c case"
  [ -s "$T/valid/$c.json" ] && ok || bad "$c: no results JSON"
done
# their JSONs against the schema in one process (jsonschema's import and the schema's check are
# most of a validation's 0.5 s of CPU); a failure names the file
"$PYS" tests/validate_results.py standards/results.schema.json "$T"/valid/no-slewing.json "$T"/valid/static.json \
  "$T"/valid/sideways-gravity.json "$T"/valid/zero-load.json "$T"/valid/pure-axial.json >/dev/null 2>"$T/err" \
  && ok || { bad "the valid cases' JSONs against the schema"; cat "$T/err" >&2; }
# 64 load cases (the most a case may have) on a bearing bolted on both rings, each circle with a
# permissible force: 3 checks per load case (static safety, the bolt force of each circle) and the
# duty's own, 211 in all for each candidate.  The array once held 160: the last checks (rating
# life, static safety...) were dropped in silence and the run passed (exit 0).  A 65th load case is
# refused by the schema.
"$SL" run -q tests/valid-input/sixty-four-load-cases.xml -o "$T/valid/lc64.pdf"; [ $? -le 1 ] && ok || bad "run of 64 load cases"
python3 - "$T/valid/lc64.json" <<'PY' && ok || bad "64 load cases: a check was dropped"
import json, sys
for s in json.load(open(sys.argv[1]))["candidates"]:
    ids = [c["id"] for c in s["checks"]]
    assert sum(i == "loadcase_static_safety" for i in ids) == 64, s["name"]
    assert sum(i.startswith("loadcase_bolt_force") for i in ids) == 128, s["name"]
    for need in ("static_safety", "service_life", "gear_normal_force", "bolt_slip", "bolt_slip_inner"):
        assert need in ids, (s["name"], need)
PY
sed 's|</load-case>\n  <spectrum|&|' tests/valid-input/sixty-four-load-cases.xml | awk '/<load-case name="lc63"/ { print "  <load-case name=\"lc64\" fstat=\"1.1\"><loads fa=\"1\" fr=\"0\" m=\"1\"/></load-case>" } { print }' >"$T/valid/lc65.xml"
expect_status 2 "a 65th load case" "$SL" validate "$T/valid/lc65.xml"
for c in no-slewing static sideways-gravity zero-load; do
  python3 - "$T/valid/$c.json" <<'PY' && ok || bad "$c: an infinite life is not null in the JSON"
import json, sys
for s in json.load(open(sys.argv[1]))["candidates"]:
    for k in ("L10_revolutions", "L10_life", "Lnm_life"):
        assert s[k]["value"] is None, (s["name"], k, s[k])
    assert [c["value"]["value"] for c in s["checks"] if c["id"] == "rating_life"] == [None], s["name"]
PY
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "L10_life_s") k = i; next } $k != "" { bad = 1 }
           END { exit bad || !k }' "$T/valid/$c-candidates.csv" && ok || bad "$c: the infinite life is not an empty CSV cell"
  if command -v pdftotext >/dev/null; then
    pdftotext -layout "$T/valid/$c.pdf" "$T/valid/$c.txt"
    grep -q "L10h = no rolling" "$T/valid/$c.txt" && ok || bad "$c: the life page does not say no rolling"
    ! grep -Eqw 'inf|nan' "$T/valid/$c.txt" && ok || { bad "$c: the report prints inf or nan"; grep -Enw 'inf|nan' "$T/valid/$c.txt" >&2; }
  fi
done
python3 - "$T/valid/zero-load.json" <<'PY' && ok || bad "zero load: the static safeties are not null (no load)"
import json, sys
for s in json.load(open(sys.argv[1]))["candidates"]:
    assert s["static_safety"]["value"] is None, s["name"]
    assert s["pass"], s["name"]
PY
python3 - "$T/valid/pure-axial.json" <<'PY' && ok || bad "pure axial: Pe and L10 against the hand values"
import json, sys
for s in json.load(open(sys.argv[1]))["candidates"]:
    pe, ca = s["equivalent_load"]["value"], s["ratings"]["Ca"]["value"]
    assert abs(pe - 98100.0) <= 1e-9 * 98100.0, (s["name"], pe)
    l10 = 1e6 * (ca / 98100.0) ** 3
    assert abs(s["L10_revolutions"]["value"] - l10) <= 1e-9 * l10, (s["name"], s["L10_revolutions"], l10)
PY

# a candidate outside its series' rule is not verified, and the others are sized (issue 23: the
# whole run exited 2).  Rothe Erde (static load capacity; standards/maker-static-rules.csv
# KD320 fr_neglect_ratio 0.10): KD 320 neglects Fr up to 10 % of |Fa|, above it the maker's
# own calculation is needed.  The largest Fr / |Fa| comes from `slewlife loads` (the kernel's
# ring load, read here by awk) and the impact load case by hand, 55 / 260 = 0.2115.
K=tests/valid-input/kd320-radial-above-10-percent.xml
expect_status 0 "run with a KD 320 candidate outside its rule" "$SL" run "$K" -o "$T/kd320/kd320.pdf"
grep -q "bearing MS4P-1250 passes every check" "$T/out" && ok || bad "kd320: the KD 600 candidate is not chosen"
"$SL" loads "$K" -o "$T/kd320/loads.csv" 2>/dev/null
share=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "Fa_N") a = i; if ($i == "Fr_N") r = i } next }
                 { fa = $a < 0 ? -$a : $a; if (fa > 0 && $r / fa > m) m = $r / fa } END { printf "%.17g", (m > 55 / 260 ? m : 55 / 260) }' "$T/kd320/loads.csv")
python3 - "$T/kd320/kd320.json" "$share" <<'PY' && ok || bad "kd320: the series rule check, the verdict of each candidate"
import json, sys
d = json.load(open(sys.argv[1]))
share = float(sys.argv[2])
assert d["chosen_bearing"] == "MS4P-1250", d["chosen_bearing"]
c = {s["name"]: s for s in d["candidates"]}
kd320, kd600 = c["MS4P-1120"], c["MS4P-1250"]
assert not kd320["pass"] and kd600["pass"]
rule = [k for k in kd320["checks"] if k["id"] == "series_rule"]
assert len(rule) == 1 and not rule[0]["pass"], rule
assert abs(rule[0]["value"]["value"] - share) <= 1e-12 * share, (rule[0]["value"], share)
assert rule[0]["limit"]["value"] == 0.1, rule[0]["limit"]
assert "needs the maker's calculation" in rule[0]["basis"]
assert any("not verified" in n for n in kd320["notes"]), kd320["notes"]
assert not any(k["id"] == "series_rule" for k in kd600["checks"])  # KD 600 has no Fr limit
PY
"$PYS" tests/validate_results.py standards/results.schema.json "$T/kd320/kd320.json" >/dev/null 2>&1 && ok || bad "kd320: the JSON against the schema"
if command -v pdftotext >/dev/null; then
  pdftotext -layout "$T/kd320/kd320.pdf" - | grep -q "MS4P-1120 .* not verified" && ok || bad "kd320: the candidates table does not say not verified"
fi

# a load case of 1e-6 N is answered, not a stop of the run (issue 23: exit 1 without outputs):
# the raceway solves it (its contacts carry about 1e-8 N), it governs nothing, so every
# candidate's verdict and the choice are those of the working-cycle case without it
expect_status 0 "run with a load case of 1e-6 N" "$SL" run tests/valid-input/near-zero-load-case.xml -o "$T/nz/nz.pdf"
expect_status 0 "run of the working-cycle case" "$SL" run cases/excavator-working-cycle.xml -o "$T/nz/wc.pdf"
python3 - "$T/nz/nz.json" "$T/nz/wc.json" <<'PY' && ok || bad "near-zero load case: the verdicts differ from the case without it"
import json, sys
nz, wc = (json.load(open(p)) for p in sys.argv[1:3])
assert nz["chosen_bearing"] == wc["chosen_bearing"], (nz["chosen_bearing"], wc["chosen_bearing"])
for a, b in zip(nz["candidates"], wc["candidates"]):
    assert a["pass"] == b["pass"], a["name"]
    ra = [k["value"]["value"] for k in a["checks"] if k["id"] == "raceway_pressure"]
    rb = [k["value"]["value"] for k in b["checks"] if k["id"] == "raceway_pressure"]
    assert ra == rb, (a["name"], ra, rb)
    lc = [k for k in a["checks"] if k["id"] == "loadcase_static_safety"]
    assert len(lc) == 1 and lc[0]["pass"] and lc[0]["value"]["value"] > 1e9, (a["name"], lc)
PY

# numbers on the command line are plain decimals and counts digits (issue 24): signs, hex,
# blanks, values beyond 2^64 and trailing text are refused, never wrapped or read another way
C=cases/excavator-working-cycle.xml
expect_status 2 "--piece=1/-1" "$SL" run $C --state="$T/x.state" --piece=1/-1
expect_status 2 "--piece beyond 2^64" "$SL" run $C --state="$T/x.state" --piece=1/99999999999999999999999
expect_status 2 "--piece= 1/2" "$SL" run $C --state="$T/x.state" "--piece= 1/2"
expect_status 2 "--hours=0x10" "$SL" run $C --state="$T/x.state" --piece=1/2 --hours=0x10
expect_status 2 "--load 0x10,0,0" "$SL" distribution $C --load 0x10,0,0
expect_status 2 "--load 1,2,3,4" "$SL" distribution $C --load 1,2,3,4
expect_status 2 "--seed ' -5'" "$SL" sweep $C --vary '/dutycycle/machine/payload/@mass=1:2:2' --seed ' -5' -o "$T/sw/y"
expect_status 2 "--slice 0x1/2" "$SL" sweep $C --vary '/dutycycle/machine/payload/@mass=1:2:2' --slice 0x1/2 -o "$T/sw/y"
expect_status 2 "--fstat 0x2" "$SL" envelope tests/hydraulics-case.xml --fstat 0x2 -o "$T/env2/e"
expect_status 2 "--joint with trailing text" "$SL" envelope tests/hydraulics-case.xml --joint boom=-0.5:0.5:3xyz -o "$T/env2/e"
expect_status 2 "--joint with a hex count" "$SL" envelope tests/hydraulics-case.xml --joint boom=-0.5:0.5:0x3 -o "$T/env2/e"
[ ! -e "$T/env2" ] && [ ! -e "$T/sw" ] && ok || bad "a refused number left outputs"

# ---- the progress line (progress.h): on a terminal only, never with -q ----------------------
# script(1) (util-linux) gives the command a pty; 300 variants on one worker take well over the half
# second after which the line appears (60 on two took 0.4 s on a quiet machine once the sweep got
# faster, and the line never came); it holds a percentage and the time left, rewritten with \r.
# The sanitizer build (SLEWLIFE_TEST_SHORT=1) sweeps 100 variants: under ASan + UBSan a variant
# costs about 48 ms of CPU (300 took 14.1 to 15.2 s of CPU, user + sys, each of the three sweeps here), so
# 100 took 5.4 to 5.9 s, well over the half second, and the three sweeps cost 17 s instead of 44
variants=300
[ "${SLEWLIFE_TEST_SHORT:-}" = 1 ] && variants=100
if command -v script >/dev/null 2>&1; then
  P="sweep cases/excavator-working-cycle.xml --vary /dutycycle/machine/payload/@mass=800:1000:$variants -j 1"
  mkdir -p "$T/prog"
  script -qec "$SL $P -o $T/prog/a" "$T/prog/tty.txt" >/dev/null 2>&1
  grep -Eq "$(printf '\r')slewlife: variants: +[0-9]+ % \(about [0-9]+ s left\)" "$T/prog/tty.txt" && ok \
    || bad "no progress line on a terminal: $(tr '\r' '|' <"$T/prog/tty.txt" | head -c 400)"
  script -qec "$SL $P -q -o $T/prog/b" "$T/prog/q.txt" >/dev/null 2>&1
  ! grep -q "% (about" "$T/prog/q.txt" && ok || bad "a progress line with -q"
  "$SL" $P -o "$T/prog/c" >/dev/null 2>"$T/prog/err"
  [ ! -s "$T/prog/err" ] && ok || bad "a progress line without a terminal: $(cat "$T/prog/err")"
  "$SL" run cases/excavator-measured.xml -o "$T/prog/r.pdf" >/dev/null 2>"$T/prog/err"; [ $? -le 1 ] || bad "run for the progress test"
  ! grep -q "% (about" "$T/prog/err" && ok || bad "run: a progress line without a terminal"
else
  echo "test_cli: script (util-linux) not installed: the progress line on a terminal is not tested"
fi

# a run killed outright (SIGKILL) leaves its hidden temporary (a state of 100-200 MB); the next
# run that writes to that folder removes it: our exact name (.slewlife- and six letters or
# digits, output.c's mkstemp template), a regular file of ours, modified before the run began
# (over a minute: two hours here); nothing else, and no other folder
D="$T/stale"; O="$T/stale-other"
mkdir -p "$D" "$O"
for f in .slewlife-AbC123 .slewlife-AbC12 .slewlife-AbC1234 .slewlife-AbC12- slewlife-AbC123 .slewlife-Fresh1 keep.txt; do
  echo x > "$D/$f"
done
echo x > "$O/.slewlife-Other1"
ln -s "$D/keep.txt" "$D/.slewlife-Link12"
touch -h -d '2 hours ago' "$D/.slewlife-AbC123" "$D/.slewlife-AbC12" "$D/.slewlife-AbC1234" "$D/.slewlife-AbC12-" \
  "$D/slewlife-AbC123" "$D/keep.txt" "$D/.slewlife-Link12" "$O/.slewlife-Other1"
owned=""
if [ "$(id -u)" = 0 ] && id nobody >/dev/null 2>&1; then # another owner's temporary (as root only)
  echo x > "$D/.slewlife-Nobody"; chown nobody "$D/.slewlife-Nobody"; touch -d '2 hours ago' "$D/.slewlife-Nobody"
  owned=.slewlife-Nobody
fi
expect_status 0 "a run beside stale temporaries" "$SL" run cases/salinic-digging.xml -q -o "$D/r.pdf"
[ ! -e "$D/.slewlife-AbC123" ] && ok || bad "the stale temporary .slewlife-AbC123 was not removed"
for f in .slewlife-AbC12 .slewlife-AbC1234 .slewlife-AbC12- slewlife-AbC123 .slewlife-Fresh1 keep.txt $owned; do
  [ -e "$D/$f" ] && ok || bad "$f was removed (not a stale temporary of ours)"
done
[ -L "$D/.slewlife-Link12" ] && [ -e "$D/keep.txt" ] && ok || bad "a link of the pattern, or its target, was removed"
[ -e "$O/.slewlife-Other1" ] && ok || bad "a stale temporary of another folder was removed"
[ "$(ls -A "$D" | grep -Ec '^\.slewlife-[A-Za-z0-9]{6}$')" = "$(echo .slewlife-Fresh1 .slewlife-Link12 $owned | wc -w)" ] && ok \
  || bad "the run left a temporary of its own"

check_report test_cli
