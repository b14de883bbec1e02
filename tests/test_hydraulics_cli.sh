#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_hydraulics_cli.sh — the cylinders through `slewlife run` and `slewlife envelope` on
# tests/hydraulics-case.xml: the JSON (with cylinders and cylinder_checks) validates against
# standards/results.schema.json, the cylinders' CSVs are there and their check agrees with the
# JSON, a relief pressure below the peak fails the run (exit 1, named); the envelope's usage
# errors (exit 2), its three outputs, a PDF of two pages, byte-identical with
# SOURCE_DATE_EPOCH, and its design cases pasted into the case pass `slewlife validate`; a
# measured cycle gets no full-rate cylinders CSV.
# The figures themselves are checked in test_hydraulics.c and test_envelope.c.
# usage: test_hydraulics_cli.sh path/to/slewlife   (from the source folder)
set -u
SL=$1
. "$(dirname "$0")/check.sh"
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
export SOURCE_DATE_EPOCH=1700000000
mkdir -p "$T/w/tests" "$T/w/standards"
cp tests/hydraulics-case.xml "$T/w/tests/"
cp standards/catalogue-sample.xml "$T/w/standards/"
CASE=$T/w/tests/hydraulics-case.xml
expect_status() { # expected-status description command...
  want=$1; what=$2; shift 2
  "$@" >"$T/out" 2>"$T/err"; got=$?
  if [ "$got" = "$want" ]; then ok; else bad "$what: exit $got, expected $want"; cat "$T/err" >&2; fi
}

# ---- run ----------------------------------------------------------------------------------
expect_status 0 "run with cylinders" "$SL" run "$CASE" -o "$T/r/h.pdf"
for f in h-cylinders.csv h-truck-loading-cylinders.csv h.json; do
  [ -s "$T/r/$f" ] && ok || bad "run: $f is missing"
done
"$PY" tests/validate_results.py standards/results.schema.json "$T/r/h.json" >"$T/out" 2>&1 \
  && ok || { bad "the JSON with cylinders against the schema"; cat "$T/out" >&2; }
grep -q '"id": "cylinder_pressure", "name": "cylinder_pressure_boom"' "$T/r/h.json" && ok || bad "no boom check in the JSON"
head -n 1 "$T/r/h-truck-loading-cylinders.csv" | grep -q '^t_s,boom_L_m,boom_F_N,boom_p_piston_Pa,boom_p_rod_Pa,stick_L_m' \
  && ok || bad "the cylinders' CSV header"
[ "$(wc -l <"$T/r/h-truck-loading-cylinders.csv")" = 1802 ] && ok || bad "the cylinders' CSV has not one row a sample"
# the JSON lists its outputs in the order run_outputs.c gives: per cycle the loads and drives, the tables,
# the cylinders' table, then per cycle their full-rate CSV (written while the samples streamed), the PDF, the JSON
"$PY" -c 'import json, sys; print(" ".join(p.rsplit("/", 1)[1] for p in json.load(open(sys.argv[1]))["outputs"]))' \
  "$T/r/h.json" >"$T/out" 2>&1
grep -q '^h-truck-loading-loads.csv h-truck-loading-drives.csv .* h-candidates.csv h-cylinders.csv h-truck-loading-cylinders.csv h.pdf h.json$' \
  "$T/out" && ok || { bad "the JSON's outputs out of order"; cat "$T/out" >&2; }
pdftotext "$T/r/h.pdf" - 2>/dev/null | grep -q "Hydraulic cylinders: force and pressures" && ok || bad "no cylinders page"
# the relief pressure of the boom below its peak (11.9 MPa in the CSV): the run fails, named
sed 's/bore="120" rod="85" count="2" unit="mm" relief-pressure="34.3"/bore="120" rod="85" count="2" unit="mm" relief-pressure="10"/' \
  "$CASE" >"$T/w/tests/low.xml"
expect_status 1 "a cylinder beyond its relief pressure" "$SL" run "$T/w/tests/low.xml" -o "$T/low/l.pdf"
grep -q "cylinder_pressure_boom: 11.94 MPa exceeds the relief pressure 10 MPa" "$T/out" && ok || { bad "the failure is not named"; cat "$T/out" >&2; }
grep -q '"verdict": "fail"' "$T/low/l.json" && ok || bad "the JSON verdict passes a cylinder beyond its relief pressure"

# ---- envelope -----------------------------------------------------------------------------
expect_status 2 "envelope without --joint" "$SL" envelope "$CASE" -o "$T/e/x"
expect_status 2 "envelope of an unknown joint" "$SL" envelope "$CASE" --joint arm=0:1:3 -o "$T/e/x"
grep -q "no body is named 'arm'" "$T/err" && ok || bad "the unknown joint is not named"
expect_status 2 "envelope with a bad count" "$SL" envelope "$CASE" --joint boom=0:1:0 -o "$T/e/x"
[ ! -e "$T/e" ] && ok || bad "a refused envelope left outputs"# a measured history with cylinders: the file has no joint motion for the pins, so the analysis
# computes no cylinder on it (hydraulics.h sl_hydraulics_takes) and no full-rate cylinders CSV
# of that cycle is written (it was the kernel's, run on a history it does not have)
mkdir -p "$T/w/cases"
awk '/^#/ || /^[a-z]/ { print; next } { if (k++ % 5 == 0) print }' cases/excavator-measured.csv >"$T/w/cases/excavator-measured.csv"
awk '/<body name="boom"/ { b = 1 } { print }
     /<inertia / && b { print "      <cylinder name=\"boom\" bore=\"120\" rod=\"85\" count=\"2\" unit=\"mm\" relief-pressure=\"34.3\" pressure-unit=\"MPa\"><parent-pin>0 0.4 -0.8</parent-pin><child-pin>0 2.5 0.4</child-pin></cylinder>"; b = 0 }' \
  cases/excavator-measured.xml | sed 's/step="0.01"/step="0.05"/' >"$T/w/cases/mc.xml"
grep -q '<cylinder name="boom"' "$T/w/cases/mc.xml" && ok || bad "the measured case with a cylinder was not made"
"$SL" run -q "$T/w/cases/mc.xml" -o "$T/mc/m.pdf" >"$T/out" 2>"$T/err"; st=$?
[ "$st" -le 1 ] && [ -s "$T/mc/m.json" ] && [ -s "$T/mc/m-site-record-loads.csv" ] && ok || { bad "the measured case with a cylinder: exit $st"; cat "$T/err" >&2; }
[ ! -e "$T/mc/m-site-record-cylinders.csv" ] && ok || bad "a measured cycle got a full-rate cylinders CSV"
grep -q 'site-record-cylinders.csv' "$T/mc/m.json" && bad "the JSON lists a measured cycle's cylinders CSV" || ok

expect_status 0 "envelope" "$SL" envelope "$CASE" --joint boom=-0.8:0.9:6 --joint stick=-0.1:1.3:5 \
  --joint bucket=-2.4:0.2:5 --speed 2 -o "$T/e/a"
for f in a-envelope.csv a-envelope-loadcases.xml a-envelope.pdf; do
  [ -s "$T/e/$f" ] && ok || bad "envelope: $f is missing"
done
[ "$(wc -l <"$T/e/a-envelope.csv")" = 151 ] && ok || bad "envelope: not one row a pose"
pdfinfo "$T/e/a-envelope.pdf" 2>/dev/null | grep -q '^Pages: *2$' && ok || bad "envelope: the PDF has not two pages"
"$SL" envelope -q "$CASE" --joint boom=-0.8:0.9:6 --joint stick=-0.1:1.3:5 --joint bucket=-2.4:0.2:5 --speed 2 \
  -o "$T/e/b" && cmp -s "$T/e/a-envelope.pdf" "$T/e/b-envelope.pdf" && ok || bad "envelope: the PDF is not reproducible"
# the design cases and the spectrum pasted after the cycle: a valid case
awk -v frag="$T/e/a-envelope-loadcases.xml" '{ print } /<\/cycle>/ { while ((getline l < frag) > 0) print l }' \
  "$CASE" >"$T/w/tests/with-cases.xml"
expect_status 0 "the case with the envelope's load cases" "$SL" validate "$T/w/tests/with-cases.xml"
grep -q 'load-case name="env-max-M"' "$T/w/tests/with-cases.xml" && ok || bad "no env-max-M load case"
check_report test_hydraulics_cli
