#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_not_verified.sh — the project's rule on missing data, check by check: a check that
# cannot be made for lack of data is "not verified" (sl_check_t.not_verified, counted), never a
# pass with a 0 or default figure.  Each attempt is a small case that lacks one check's data;
# the reference is the rule itself (sizing.h sl_check_t.not_verified: value, limit and
# utilisation null, pass false, the basis naming what is missing) and, for a mixed case, the
# same check of the computed cycle alone (a run without the measured cycle).
#  - cylinder_pressure (hydraulics.h): every cycle measured, so no joint motion and no cylinder
#    force: not verified, peaks null in the JSON, empty cells in BASE-cylinders.csv (the
#    results' convention for a value that does not exist), "n/v" in the PDF, exit 1 and the
#    verdict "not verified"; a mixed case (one computed, one measured cycle) keeps the
#    computed cycle's check and names the measured one as not in it; a computed case unchanged.
#  - gear_tangential_force, gear_normal_force: a bearing with <gear> on a cycle measured without
#    the slew torque Q1 (the checks were left out), and on a duty of spectra only (a row holds no
#    Q1: the peak was 0 N, a pass).
#  - bolt_slip, bolt_endurance on a duty of spectra only (no slew torque: T was 0; no load
#    sequence, so no rainflow cycle: the damage was 0, a pass).
#  - detail_damage on a duty of spectra only (no load cycle of the detail: the damage was 0).
#  - small_oscillation on a duty of spectra only (a row gives no oscillation range: the check was
#    left out); with the duty's periodic full rotations it is made, a pass.
#  - bolt and detail fatigue on a mixed duty (cycles and a spectrum): a spectrum row gives no load
#    cycle of their stress, so the damage is the cycles' alone and the basis says the share is not in it.
#  - the sweep: a row of a variant whose run is not verified says "not verified" (it was a pass).
# usage: test_not_verified.sh path/to/slewlife   (from the source folder)
set -u
SL=$1
. "$(dirname "$0")/check.sh"
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
export SOURCE_DATE_EPOCH=1700000000
mkdir -p "$T/cases" "$T/standards"
cp standards/catalogue-sample.xml "$T/standards/"
# a JSON field by a Python expression on the parsed file j: jq j.json 'expr'
jq() { "$PY" -c "import json,sys; j=json.load(open(sys.argv[1])); print($2)" "$1"; }
schema() { # file: it validates against the results schema (a copy as it is now, all of them in one
  # process at the end, schema_all: jsonschema's import and the schema's check are most of a
  # validation's 0.5 s of CPU)
  mkdir -p "$T/schema"; ns=$(($(ls "$T/schema" | wc -l) + 1))
  cp "$1" "$T/schema/$ns-$(basename "$1")" && ok || bad "$1: no results JSON"
}
schema_all() { # every file given to schema against the results schema; a failure names the copy
  "$PY" tests/validate_results.py standards/results.schema.json "$T"/schema/*.json >"$T/v" 2>&1 && ok ||
    { bad "a results JSON against the schema"; cat "$T/v" >&2; }
}
CYL='<cylinder name="boom" bore="120" rod="85" count="2" unit="mm" relief-pressure="34.3" pressure-unit="MPa"><parent-pin>0 0.4 -0.8</parent-pin><child-pin>0 2.5 0.4</child-pin></cylinder>'
with_cylinder() { # case: the boom cylinder of tests/test_hydraulics_cli.sh on the boom's joint
  awk -v cyl="      $CYL" '/<body name="boom"/ { b = 1 } { print } /<inertia / && b { print cyl; b = 0 }' "$1"
}

# ---- the cases ----------------------------------------------------------------------------
# measured only: the shipped measured history (every fifth sample) with a cylinder
awk '/^#/ || /^[a-z]/ { print; next } { if (k++ % 5 == 0) print }' cases/excavator-measured.csv >"$T/cases/excavator-measured.csv"
with_cylinder cases/excavator-measured.xml | sed 's/step="0.01"/step="0.05"/' >"$T/cases/measured.xml"
# mixed: the same and the computed truck-loading cycle of the same machine, half the duty each
sed -n '/<cycle name="truck-loading"/,/<\/cycle>/p' cases/excavator-working-cycle.xml \
  | sed 's/step="0.01"/step="0.05"/' >"$T/tl.xml"
awk -v frag="$T/tl.xml" '{ print } /<\/cycle>/ && !done { while ((getline l < frag) > 0) print l; done = 1 }' "$T/cases/measured.xml" \
  | sed 's|<use cycle="site-record" share="1" cycles-per-hour="50"/>|<use cycle="site-record" share="0.5" cycles-per-hour="50"/><use cycle="truck-loading" share="0.5" cycles-per-hour="150"/>|' \
  >"$T/cases/mixed.xml"
# computed only: the shipped working cycle with the cylinder, at the same step
with_cylinder cases/excavator-working-cycle.xml | sed 's/step="0.01"/step="0.05"/' >"$T/cases/computed.xml"
for c in measured mixed computed; do
  grep -q '<cylinder name="boom"' "$T/cases/$c.xml" && ok || bad "the $c case has no cylinder"
done
grep -q '<use cycle="truck-loading" share="0.5"' "$T/cases/mixed.xml" && grep -c '<cycle name=' "$T/cases/mixed.xml" | grep -q '^2$' \
  && ok || bad "the mixed case has not two cycles"

# ---- bad input first: every cycle measured ------------------------------------------------
"$SL" run "$T/cases/measured.xml" -o "$T/m/m.pdf" >"$T/out" 2>"$T/err"; st=$?
[ "$st" = 1 ] && ok || { bad "measured only: exit $st, expected 1 (not verified)"; cat "$T/err" >&2; }
grep -q "cylinder_pressure_boom: not verified: no cycle with joint motion: the cylinder forces are not known" "$T/out" \
  && ok || { bad "measured only: the run does not say the cylinder is not verified"; cat "$T/out" >&2; }
J=$T/m/m.json
schema "$J"
[ "$(jq "$J" "j['verdict']")" = "not verified" ] && ok || bad "measured only: the verdict is not 'not verified'"
[ "$(jq "$J" "[(c['not_verified'], c['pass'], c['value']['value'], c['limit']['value'], c['utilisation']['value'], c['cycle']) for c in j['cylinder_checks']]")" \
  = "[(True, False, None, None, None, None)]" ] && ok || bad "measured only: the check is not 'not verified' with null figures: $(jq "$J" "j['cylinder_checks']")"
jq "$J" "j['cylinder_checks'][0]['basis']" | grep -q "^not verified: no cycle with joint motion: the cylinder forces are not known (measured cycle 'site-record'" \
  && ok || bad "measured only: the basis does not say why: $(jq "$J" "j['cylinder_checks'][0]['basis']")"
[ "$(jq "$J" "[j['cylinders'][0][k]['value'] for k in ('force_max','force_min','piston_pressure_max','rod_pressure_max','length_min','length_max')]")" \
  = "[None, None, None, None, None, None]" ] && ok || bad "measured only: the cylinder's peaks are not null: $(jq "$J" "j['cylinders']")"
# the CSV: the peaks, the utilisation, the cycle and time empty (not known), pass 0
[ "$(sed -n 2p "$T/m/m-cylinders.csv")" = "boom,boom,2,0.12,0.085,34300000,,,,,,,0,,0,," ] && ok \
  || bad "measured only: the cylinders' CSV: $(sed -n 2p "$T/m/m-cylinders.csv")"
pdftotext -layout "$T/m/m.pdf" - 2>/dev/null >"$T/m.txt"
grep -q "cylinder_pressure_boom .*n/v" "$T/m.txt" && ok || bad "measured only: the report's checks table has no n/v for the cylinder"
grep -q "not verified: no cycle with joint motion" "$T/m.txt" && ok || bad "measured only: the report's cylinder table does not say not verified"
grep -q "The cylinders' pressures are not verified" "$T/m.txt" && ok || bad "measured only: the report's verdict line does not name the cylinders"

# ---- mixed: the computed cycle's check, the measured cycle named as not in it -------------
"$SL" run -q "$T/cases/mixed.xml" -o "$T/x/x.pdf" >"$T/out" 2>"$T/err"; st=$?
[ "$st" -le 1 ] && [ -s "$T/x/x.json" ] && ok || { bad "mixed: exit $st"; cat "$T/err" >&2; }
"$SL" run -q "$T/cases/computed.xml" -o "$T/c/c.pdf" >"$T/out" 2>"$T/err"; st=$?
[ "$st" -le 1 ] && [ -s "$T/c/c.json" ] && ok || { bad "computed: exit $st"; cat "$T/err" >&2; }
schema "$T/x/x.json"
schema "$T/c/c.json"
X=$T/x/x.json C=$T/c/c.json
[ "$(jq "$X" "('not_verified' in j['cylinder_checks'][0], j['cylinder_checks'][0]['pass'], j['cylinder_checks'][0]['cycle'])")" \
  = "(False, True, 'truck-loading')" ] && ok || bad "mixed: the check is not the computed cycle's: $(jq "$X" "j['cylinder_checks']")"
# the reference: the same cylinder on the computed cycle alone
[ "$(jq "$X" "j['cylinder_checks'][0]['value']['value']")" = "$(jq "$C" "j['cylinder_checks'][0]['value']['value']")" ] && ok \
  || bad "mixed: the peak pressure differs from the computed cycle's alone"
jq "$X" "j['cylinder_checks'][0]['basis']" | grep -q "; not in it: measured cycle 'site-record' (no joint motion)$" \
  && ok || bad "mixed: the basis does not name the measured cycle: $(jq "$X" "j['cylinder_checks'][0]['basis']")"
# the computed case: a value well above 0 (the boom holds the arm up: 11.9 MPa, test_hydraulics_cli.sh), no not_verified
[ "$(jq "$C" "('not_verified' in j['cylinder_checks'][0], j['cylinder_checks'][0]['value']['value'] > 5e6, 'not in it' in j['cylinder_checks'][0]['basis'])")" \
  = "(False, True, False)" ] && ok || bad "computed: the check changed: $(jq "$C" "j['cylinder_checks']")"
[ "$(jq "$C" "j['verdict']")" != "not verified" ] && ok || bad "computed: the verdict is not verified"

# ---- gear_tangential_force, gear_normal_force: a bearing with <gear>, the slew torque not known --
# the maker's case (cases/excavator-22t-maker.xml, both candidates with <gear>) with its computed
# cycle replaced by the measured history, which has no Q1: the gear's force is not known
sed -n '/<cycle name="site-record">/,/<\/cycle>/p' cases/excavator-measured.xml | sed 's/step="0.01"/step="0.05"/' >"$T/mcyc.xml"
awk -v frag="$T/mcyc.xml" '/<cycle name="truck-loading"/ { skip = 1; while ((getline l < frag) > 0) print l } !skip { print } /<\/cycle>/ { skip = 0 }' \
  cases/excavator-22t-maker.xml | sed 's|<use cycle="truck-loading" share="0.85" cycles-per-hour="140"/>|<use cycle="site-record" share="0.85" cycles-per-hour="47"/>|' \
  >"$T/cases/gear-measured.xml"
[ "$(grep -c '<gear ' "$T/cases/gear-measured.xml")" -ge 2 ] && grep -q '<use cycle="site-record"' "$T/cases/gear-measured.xml" \
  && ok || bad "the measured case with a gear was not made"
"$SL" run -q "$T/cases/gear-measured.xml" -o "$T/g/g.pdf" >"$T/out" 2>"$T/err"; st=$?
[ "$st" = 1 ] && ok || { bad "gear, measured: exit $st, expected 1 (not verified)"; cat "$T/err" >&2; }
G=$T/g/g.json
schema "$G"
[ "$(jq "$G" "sorted(set((k['id'], k.get('not_verified', False), k['pass'], k['value']['value']) for c in j['candidates'] for k in c['checks'] if k['id'].startswith('gear_')))")" \
  = "[('gear_normal_force', True, False, None), ('gear_tangential_force', True, False, None)]" ] && ok \
  || bad "gear, measured: the gear checks are not 'not verified' on every candidate: $(jq "$G" "[(k['id'], k['value'], k['pass']) for c in j['candidates'] for k in c['checks'] if 'gear' in k['id']]")"
jq "$G" "[k['basis'] for k in j['candidates'][0]['checks'] if k['id'] == 'gear_tangential_force'][0]" \
  | grep -q "needs the slew torque Q1 of every working cycle (cycle 'site-record' is measured without it)" && ok || bad "gear, measured: the basis does not say what is missing"
grep -q '^MS4P-1120,gear_tangential_force,gear tangential force (peak),,,N,,0,' "$T/g/g-checks.csv" && ok || bad "gear, measured: the checks CSV row"
# the same bearings on a duty of spectra only (the maker's case without its cycle's use): a row
# holds no Q1 (the friction torque only), so the drive's peak is not known; it was 0 N, a pass
sed -e 's|<use cycle="truck-loading" share="0.85" cycles-per-hour="140"/>||' \
    -e 's|<use spectrum="repositioning" share="0.15"/>|<use spectrum="repositioning" share="1"/>|' cases/excavator-22t-maker.xml >"$T/cases/gear-spectra.xml"
grep -q '<use cycle=' "$T/cases/gear-spectra.xml" && bad "the spectra-only case still uses its cycle" || ok
"$SL" run -q "$T/cases/gear-spectra.xml" -o "$T/s/s.pdf" >"$T/out" 2>"$T/err"; st=$?
[ "$st" -le 1 ] && [ -s "$T/s/s.json" ] && ok || { bad "gear, spectra only: exit $st"; cat "$T/err" >&2; }
S=$T/s/s.json
schema "$S"
[ "$(jq "$S" "sorted(set((k['id'], k.get('not_verified', False), k['pass'], k['value']['value']) for c in j['candidates'] for k in c['checks'] if k['id'].startswith('gear_')))")" \
  = "[('gear_normal_force', True, False, None), ('gear_tangential_force', True, False, None)]" ] && ok \
  || bad "gear, spectra only: the gear checks are not 'not verified': $(jq "$S" "[(k['id'], k['value'], k['pass']) for c in j['candidates'] for k in c['checks'] if 'gear' in k['id']]")"
# the bolts on that duty: a spectrum row is a held load with no sequence (no rainflow cycle of the
# bolt load: the endurance damage was 0, a pass) and no slew torque (the slip's T was 0 kN m)
[ "$(jq "$S" "sorted(set((k['id'], k.get('not_verified', False), k['pass'], k['value']['value']) for c in j['candidates'] for k in c['checks'] if k['id'] in ('bolt_endurance', 'bolt_slip')))")" \
  = "[('bolt_endurance', True, False, None), ('bolt_slip', True, False, None)]" ] && ok \
  || bad "bolts, spectra only: endurance and slip are not 'not verified': $(jq "$S" "[(k['id'], k['value'], k['pass']) for c in j['candidates'] for k in c['checks'] if k['id'] in ('bolt_endurance', 'bolt_slip')]")"
jq "$S" "[k['basis'] for k in j['candidates'][0]['checks'] if k['id'] == 'bolt_endurance'][0]" \
  | grep -q "needs a working cycle in the duty (a spectrum's rows give no load sequence" && ok || bad "bolts, spectra only: the endurance basis does not say why"
# small_oscillation on that duty: the ring turns (the rows' speeds) but a row gives no oscillation
# range, so the oscillations below the critical angle are not known; the check was left out
[ "$(jq "$S" "sorted(set((k['id'], k.get('not_verified', False), k['pass'], k['value']['value']) for c in j['candidates'] for k in c['checks'] if k['id'] == 'small_oscillation'))")" \
  = "[('small_oscillation', True, False, None)]" ] && [ "$(jq "$S" "len([k for c in j['candidates'] for k in c['checks'] if k['id'] == 'small_oscillation'])")" = 2 ] && ok \
  || bad "small oscillation, spectra only: not 'not verified' on each candidate: $(jq "$S" "[(k['id'], k['value'], k['pass']) for c in j['candidates'] for k in c['checks'] if k['id'] == 'small_oscillation']")"
jq "$S" "[k['basis'] for k in j['candidates'][0]['checks'] if k['id'] == 'small_oscillation'][0]" \
  | grep -q "needs the oscillation ranges of a working cycle in the duty (a spectrum's rows give speeds and shares of time, no range)" \
  && ok || bad "small oscillation, spectra only: the basis does not say why"
# the duty's periodic full rotations cover the oscillations (sizing.c small_oscillation_check's rule):
# with them the check is made on that duty, 0 per hour below the critical angle, a pass
sed 's|<duty hours-per-year=|<duty full-rotations-per-hour="2" hours-per-year=|' "$T/cases/gear-spectra.xml" >"$T/cases/full-spectra.xml"
"$SL" run -q "$T/cases/full-spectra.xml" -o "$T/f/f.pdf" >"$T/out" 2>"$T/err"
[ "$(jq "$T/f/f.json" "sorted(set((k.get('not_verified', False), k['pass'], k['value']['value']) for c in j['candidates'] for k in c['checks'] if k['id'] == 'small_oscillation'))")" \
  = "[(False, True, 0)]" ] && ok || bad "small oscillation, spectra only with full rotations: not a pass: $(jq "$T/f/f.json" "[k for c in j['candidates'] for k in c['checks'] if k['id'] == 'small_oscillation']")"
# the maker's case (its cycle slews): the check is made on the cycle as before
"$SL" run -q cases/excavator-22t-maker.xml -o "$T/k/k.pdf" >"$T/out" 2>"$T/err"
[ "$(jq "$T/k/k.json" "sorted(set(k.get('not_verified', False) for c in j['candidates'] for k in c['checks'] if k['id'] == 'small_oscillation'))")" \
  = "[False]" ] && ok || bad "small oscillation, the maker's case: not made on its cycle"

# detail_damage on that duty with the measured case's weld detail: no load sequence, no rainflow
# cycle of M (its damage was 0, a pass)
awk '/<bearing name="MS4P-1120"/ { print "  <structure><detail name=\"ring-weld\" signal=\"M\" stress-factor=\"0.25\" unit=\"MPa/(kN·m)\" category=\"EN1993-1-9:71\"/></structure>" } { print }' \
  "$T/cases/gear-spectra.xml" >"$T/cases/detail-spectra.xml"
"$SL" run "$T/cases/detail-spectra.xml" -o "$T/d/d.pdf" >"$T/out" 2>"$T/err"; st=$?
[ "$st" -le 1 ] && [ -s "$T/d/d.json" ] && ok || { bad "detail, spectra only: exit $st"; cat "$T/err" >&2; }
schema "$T/d/d.json"
[ "$(jq "$T/d/d.json" "[(k['id'], k.get('not_verified', False), k['pass'], k['value']['value']) for k in j['structure_checks']]")" \
  = "[('detail_damage', True, False, None)]" ] && ok || bad "detail, spectra only: not 'not verified': $(jq "$T/d/d.json" "j['structure_checks']")"
grep -q "damage of ring-weld: not verified: needs a working cycle in the duty" "$T/out" && ok || bad "detail, spectra only: the run does not name it"

# ---- mixed duty: working cycles and a spectrum (the maker's case, 15 % repositioning) -------
# a spectrum row is a steady level of the ring load with its share of time: it rolls (the raceway
# life counts its revolutions) but gives no load cycle of the most loaded bolt's force or of a
# detail's signal, so the fatigue damage is the cycles' alone and its basis says the spectrum's
# share is not in it.  Reference: the same case with the spectrum's use replaced by the cycle's
# rate over the whole time (share 1, 0.85 x 140 = 119 cycles per hour): the same damage, no note.
# The bolts without <vdi2230> (EN 1993-1-9 category 50, a damage above 0) and the ring-weld detail.
awk '/<bearing name="MS4P-1120"/ { print "  <structure><detail name=\"ring-weld\" signal=\"M\" stress-factor=\"0.25\" unit=\"MPa/(kN·m)\" category=\"EN1993-1-9:71\"/></structure>" } { print }' \
  cases/excavator-22t-maker.xml | sed -e '/<vdi2230/,/\/>/d' -e 's|<bolts count=|<bolts permissible-force="200" count=|' >"$T/cases/mixed-spectrum.xml"
sed -e 's|<use spectrum="repositioning" share="0.15"/>||' \
    -e 's|<use cycle="truck-loading" share="0.85" cycles-per-hour="140"/>|<use cycle="truck-loading" share="1" cycles-per-hour="119"/>|' \
  "$T/cases/mixed-spectrum.xml" >"$T/cases/cycle-only.xml"
grep -q '<use spectrum=' "$T/cases/cycle-only.xml" && bad "the cycle-only case still uses the spectrum" || ok
for c in mixed-spectrum cycle-only; do
  "$SL" run -q "$T/cases/$c.xml" -o "$T/$c/$c.pdf" >"$T/out" 2>"$T/err"; st=$?
  [ "$st" -le 1 ] && [ -s "$T/$c/$c.json" ] && ok || { bad "mixed duty: $c: exit $st"; cat "$T/err" >&2; }
done
X=$T/mixed-spectrum/mixed-spectrum.json Y=$T/cycle-only/cycle-only.json
schema "$X"
fat="[(c['name'], k['id'], k['value']['value']) for c in j['candidates'] for k in c['checks'] if k['id'] == 'bolt_fatigue_damage'] + [(k['name'], k['id'], k['value']['value']) for k in j['structure_checks']]"
[ "$(jq "$X" "$fat")" = "$(jq "$Y" "$fat")" ] && [ "$(jq "$X" "len([v for _, _, v in $fat if v and v > 0])")" = 3 ] && ok \
  || bad "mixed duty: the fatigue damage is not the cycles' alone: $(jq "$X" "$fat") against $(jq "$Y" "$fat")"
note="not in it: spectrum 'repositioning', 15 % of the operating time (steady load levels: no load cycle of"
[ "$(jq "$X" "[k['basis'].endswith(\"$note the bolt load)\") for c in j['candidates'] for k in c['checks'] if k['id'] == 'bolt_fatigue_damage'] + [k['basis'].endswith(\"$note M)\") for k in j['structure_checks']]")" \
  = "[True, True, True]" ] && ok || bad "mixed duty: the fatigue bases do not say the spectrum's share is not in them: $(jq "$X" "[k['basis'] for k in j['structure_checks']]")"
grep -q "not in it: spectrum" "$Y" && bad "mixed duty: the cycle-only case names a spectrum" || ok
# the shipped maker's case (with <vdi2230>): the endurance's basis says it too
"$SL" run -q cases/excavator-22t-maker.xml -o "$T/mk/mk.pdf" >"$T/out" 2>"$T/err"
[ "$(jq "$T/mk/mk.json" "[k['basis'].endswith(\"$note the bolt load)\") for c in j['candidates'] for k in c['checks'] if k['id'] == 'bolt_endurance']")" \
  = "[True, True]" ] && ok || bad "mixed duty: the maker's case's bolt endurance basis: $(jq "$T/mk/mk.json" "[k['basis'] for c in j['candidates'] for k in c['checks'] if k['id'] == 'bolt_endurance']")"

# ---- the sweep: a row says "not verified" where the run of its variant does ---------------
# two variants of the measured case with a gear (its chosen bearing's gear checks not verified),
# each row against the run of that variant: the sweep's pass was 1 for such a row (sweep.c)
"$SL" sweep "$T/cases/gear-measured.xml" --vary '//duty/use/@cycles-per-hour=40,47' -o "$T/w/w" >"$T/out" 2>"$T/err"; st=$?
[ "$st" = 0 ] && [ -s "$T/w/w-sweep.csv" ] && ok || { bad "sweep, not verified: exit $st"; cat "$T/err" >&2; }
for rate in 40 47; do
  sed "s|cycles-per-hour=\"47\"|cycles-per-hour=\"$rate\"|" "$T/cases/gear-measured.xml" >"$T/cases/gear-measured-$rate.xml"
  "$SL" run -q "$T/cases/gear-measured-$rate.xml" -o "$T/w/r$rate.pdf" >"$T/out" 2>"$T/err"; st=$?
  [ "$st" = 1 ] && [ "$(jq "$T/w/r$rate.json" "j['verdict']")" = "not verified" ] && ok \
    || bad "sweep, not verified: the run at $rate/h is not 'not verified' (exit $st)"
  "$PY" - "$T/w/w-sweep.csv" "$T/w/r$rate.json" "$rate" <<'EOF2' && ok || bad "sweep, not verified: the row at $rate/h against its run"
import csv, json, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if float(r["use_cycles_per_hour_1_h"]) == float(sys.argv[3])]
assert len(rows) == 1, rows
row, run = rows[0], json.load(open(sys.argv[2]))
assert row["status"] == "ok", row
assert row["chosen"] == (run["chosen_bearing"] or "none"), (row["chosen"], run["chosen_bearing"])
assert row["verdict"] == run["verdict"], (row["verdict"], run["verdict"])
assert row["pass"] == ("1" if run["verdict"] == "pass" else "0"), (row["pass"], run["verdict"])
EOF2
done

# ---- one verdict: the PDF's headline says what the JSON's verdict says ---------------------
# every run above, and the computed case with its cylinder beyond the relief pressure: that run
# fails (analysis/run.c sl_run_verdict_name: a failing check of the run fails it whatever else is
# not verified), and the PDF's headline must say FAIL (it said NOT VERIFIED when the chosen
# bearing had a check not verified: the headline worked the verdict out again)
mkdir -p "$T/cf"
sed 's/relief-pressure="34.3"/relief-pressure="0.5"/' "$T/cases/computed.xml" >"$T/cases/cf.xml"
"$SL" run -q "$T/cases/cf.xml" -o "$T/cf/cf.pdf" >"$T/out" 2>"$T/err" || [ -s "$T/cf/cf.json" ] || cat "$T/err" >&2
for pdf in "$T"/*/*.pdf; do
  json=${pdf%.pdf}.json
  [ -f "$json" ] || continue
  v=$(jq "$json" "j['verdict']")
  # the first verdict word of the title page: NOT VERIFIED, FAIL or PASS before a colon
  h=$(pdftotext -f 1 -l 1 "$pdf" - 2>/dev/null | grep -o -m1 -E '(NOT VERIFIED|FAIL|PASS):' | tr -d :)
  case "$v" in pass) w=PASS ;; fail) w=FAIL ;; "not verified") w="NOT VERIFIED" ;; *) w="" ;; esac
  [ -z "$w" ] || [ "$h" = "$w" ] && ok || bad "$(basename "$pdf"): the PDF's headline says '$h', the JSON's verdict '$v'"
done
[ "$(jq "$T/cf/cf.json" "j['verdict']")" = fail ] && ok || bad "the case with a cylinder beyond relief does not fail"

schema_all
check_report test_not_verified
