#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_schema.sh — every results JSON the runs of the reference cases give (each
# cases/*.xml; a case with no candidates; a two-cycle case; a failed sizing) validates against
# standards/results.schema.json with Debian's python3-jsonschema, and the schema is strict
# (a renamed key, a changed unit, an unknown check id are refused).  Also: the loads and
# drive CSVs are BASE-CYCLE-*.csv whatever the number of cycles, every numeric column of
# every CSV is named NAME_UNIT (or is dimensionless, or has a unit column beside it), and no
# CSV holds -0, nan or inf.  Every other JSON writer too: the raceway load distribution of every
# shipped case with a <raceway> bearing (standards/distribution.schema.json, strict likewise),
# the merged results of `slewlife merge` (results.schema.json); the study CSVs (sweep, its
# parameters' sidecar, tornado, Monte Carlo) have plain NAME_UNIT columns.
# The runs of the shipped cases are the fixture case_runs' (tests/case_runs.sh, RUNS; without
# RUNS this test runs them itself), copied here: the report_text test reads the same runs.
# usage: test_schema.sh path/to/slewlife [RUNS]   (from the source folder)
set -u
SL=$1
. "$(dirname "$0")/check.sh"
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
SCHEMA=standards/results.schema.json
RUNS=${2:-}
if [ -z "$RUNS" ]; then RUNS=$T/runs; sh "$(dirname "$0")/case_runs.sh" "$SL" "$RUNS" >/dev/null || bad "case_runs.sh failed"; fi

for c in cases/*.xml; do
  name=$(basename "$c" .xml)
  if [ ! -s "$RUNS/$name.rc" ]; then bad "run $c: not in $RUNS (the fixture case_runs)"; continue; fi
  got=$(cat "$RUNS/$name.rc")  # 1: a check fails, all written
  [ "$got" -le 1 ] && ok || { bad "run $c: exit $got"; cat "$RUNS/$name.err" >&2; }
  for f in "$RUNS/$name".json "$RUNS/$name".pdf "$RUNS/$name"-*.csv; do [ -e "$f" ] && cp "$f" "$T/"; done
done
grep -q '"candidates"' "$T/salinic-digging.json" && bad "salinic-digging was meant to have no candidates" || ok

# two cycles: the second is the first again under another name; the first's files keep their names
awk '/<cycle name="digging">/ { c = 1 } c { buf = buf $0 "\n" } { print } /<\/cycle>/ && c { c = 0; gsub(/name="digging">/, "name=\"digging-again\">", buf); printf "%s", buf }' \
  cases/salinic-digging.xml > "$T/two.xml"
mkdir "$T/one" "$T/two"
"$SL" run cases/salinic-digging.xml -o "$T/one/r.pdf" >/dev/null 2>&1 && ok || bad "run of one cycle"
"$SL" run "$T/two.xml" -o "$T/two/r.pdf" >/dev/null 2>"$T/err" && ok || { bad "run of two cycles"; cat "$T/err" >&2; }
[ -f "$T/one/r-digging-loads.csv" ] && [ -f "$T/one/r-digging-drives.csv" ] && [ ! -e "$T/one/r-loads.csv" ] \
  && ok || bad "one cycle: loads and drives are not BASE-CYCLE-*.csv: $(ls "$T/one")"
[ -f "$T/two/r-digging-loads.csv" ] && [ -f "$T/two/r-digging-again-loads.csv" ] && [ -f "$T/two/r-digging-again-drives.csv" ] \
  && ok || bad "two cycles: $(ls "$T/two")"
cmp -s "$T/one/r-digging-loads.csv" "$T/two/r-digging-loads.csv" && ok || bad "adding a cycle changed the first cycle's loads"
grep -q '^digging-again,M,' "$T/two/r-peaks.csv" && ok || bad "the peaks table does not name the second cycle"

"$PY" tests/validate_results.py --strict-selftest "$SCHEMA" "$T"/*.json "$T/one/r.json" "$T/two/r.json" >"$T/out" 2>&1 \
  && ok || { bad "results JSON against $SCHEMA"; cat "$T/out" >&2; }

# the distribution JSON of every shipped case that has a bearing with a <raceway> (exit 2 without
# one), at a load point, at no load (null safeties) and beyond the pressure limit (exit 1)
mkdir "$T/dist" "$T/merge"
nd=0
for c in cases/*.xml; do
  name=$(basename "$c" .xml)
  for l in 600e3,20e3,300e3 0,0,0 8e6,0,2e6; do
    "$SL" distribution -q "$c" --load "$l" -o "$T/dist/$name-$l.json" 2>"$T/err"; got=$?
    [ "$got" -le 2 ] && ok || { bad "distribution $c --load $l: exit $got"; cat "$T/err" >&2; }
    [ "$got" -le 1 ] && nd=$((nd + 1))
  done
done
[ "$nd" -ge 6 ] && ok || bad "only $nd distribution JSONs: the shipped cases lost their raceways?"
"$PY" tests/validate_results.py --strict-selftest standards/distribution.schema.json "$T"/dist/*.json >"$T/out" 2>&1 \
  && ok || { bad "distribution JSON against standards/distribution.schema.json"; cat "$T/out" >&2; }
# a distribution JSON is not a results file, nor the reverse: the schemas tell them apart
"$PY" tests/validate_results.py standards/results.schema.json "$(ls "$T"/dist/*.json | head -1)" >/dev/null 2>&1 \
  && bad "a distribution JSON passes the results schema" || ok
"$PY" tests/validate_results.py standards/distribution.schema.json "$T/salinic-digging.json" >/dev/null 2>&1 \
  && bad "a results JSON passes the distribution schema" || ok

# the merge of each shipped case's state: its results JSON against the results schema (a
# state cannot hold a raceway's distribution yet: such a case is refused with exit 2 and said so)
nm=0
for c in cases/*.xml; do
  name=$(basename "$c" .xml)
  "$SL" run -q "$c" -o "$T/merge/$name-run.pdf" --state="$T/merge/$name.state" 2>"$T/err"; got=$?
  if [ "$got" = 2 ] && grep -q "an analysis state cannot hold it yet" "$T/err"; then ok; continue; fi
  [ "$got" -le 1 ] && ok || { bad "run --state $c: exit $got"; cat "$T/err" >&2; }
  "$SL" merge -q "$T/merge/$name.state" -o "$T/merge/$name.pdf" 2>"$T/err"; got=$?
  [ "$got" -le 1 ] && [ -s "$T/merge/$name.json" ] && { ok; nm=$((nm + 1)); } || { bad "merge $c: exit $got"; cat "$T/err" >&2; }
done
[ "$nm" -ge 2 ] && ok || bad "only $nm shipped cases merged"
"$PY" tests/validate_results.py --strict-selftest "$SCHEMA" "$T"/merge/*.json >"$T/out" 2>&1 \
  && ok || { bad "merged results JSON against $SCHEMA"; cat "$T/out" >&2; }

# the study CSVs: plain names (no quoting), a parameter's column ends in its unit's suffix
MASS=/dutycycle/machine/payload/@mass
mkdir "$T/st"
"$SL" sweep -q cases/excavator-working-cycle.xml --tornado "$MASS=+-10" --tornado '//duty/@target-years=10' -j 2 -o "$T/st/t"; got=$?
[ "$got" -le 1 ] && ok || bad "tornado: exit $got"
"$SL" sweep -q cases/excavator-working-cycle.xml --dist "$MASS=uniform:800:1000" --mc 3 -j 2 -o "$T/st/m"; got=$?
[ "$got" -le 1 ] && ok || bad "Monte Carlo: exit $got"
for f in "$T"/st/*.csv; do
  head -1 "$f" | tr ',' '\n' | grep -qv '^[A-Za-z0-9_]*$' && bad "$(basename "$f"): a column that is not a plain name: $(head -1 "$f")" || ok
  ! grep -Eqi '_h(,|$)' "$f" && ok || bad "$(basename "$f"): a column in hours (the CSVs give lives in s)"
done
"$PY" - "$T/st/t-sweep-parameters.csv" "$T/st/t-sweep.csv" "$T/st/t-tornado.csv" "$T/st/m-mc.csv" <<'PY' && ok || bad "the study CSVs' parameter columns, units and sidecar"
import csv, sys
side = list(csv.DictReader(open(sys.argv[1])))
# the schema documents the payload's mass in kg (mass-unit unset) and target-years in years
assert [(r["column"], r["unit"], r["path"]) for r in side] == [
    ("payload_mass_kg", "kg", "/dutycycle/machine/payload/@mass"),
    ("duty_target_years_years", "years", "//duty/@target-years")], side
head = next(csv.reader(open(sys.argv[2])))
assert head[1:3] == ["payload_mass_kg", "duty_target_years_years"], head
for col in ("Lnm_s", "L10_s", "case_bearing_Lnm_s", "target_s", "rating_life_value_s", "static_safety_value"):
    assert col in head, col
tor = list(csv.DictReader(open(sys.argv[3])))
assert [(r["parameter"], r["unit"]) for r in tor] == [("payload_mass_kg", "kg"), ("duty_target_years_years", "years")], tor
mc = next(csv.DictReader(open(sys.argv[4])))
assert "Lnm_p50_s" in mc and "target_s" in mc, list(mc)
# the target: 10 years of the case's hours-per-year, in seconds (1500 h/year: 1500 * 10 * 3600)
assert float(mc["target_s"]) == 1500 * 10 * 3600, mc["target_s"]
PY

# the CSVs: a unit in every numeric column name (the dimensionless ones listed), no -0/nan/inf
for f in "$T"/*.csv "$T"/one/*.csv "$T"/two/*.csv; do
  ! grep -Eqi '(^|,)-0(,|$)|(^|,)-?(nan|inf)' "$f" && ok || bad "$f holds -0, nan or inf"
  head -1 "$f" | tr ',' '\n' | while read -r col; do
    case $col in
      *_s|*_m|*_N|*_Nm|*_rad|*_rad_s|*_rad_s2|*_1_s) ;;                    # NAME_UNIT
      kappa|Lambda|static_safety|a1|a_iso|cycles|from_geometry|pass|chosen|sample|time_share|level|above_normal|fstat) ;; # dimensionless
      min|max|value|limit|x|y) ;;                                          # unit in a unit column
      cycle|signal|unit|x_unit|y_unit|curve|owner|id|check|phase|where|basis|bearing|type|utilisation|source) ;; # text, ratio
      *) echo "$f: column '$col' has no unit suffix"; exit 1 ;;
    esac
  done && ok || bad "$(basename "$f"): a column without a unit"
done
for f in "$T"/*-peaks.csv "$T"/*-checks.csv "$T"/*-lubrication-curves.csv; do
  head -1 "$f" | grep -q 'unit' && ok || bad "$f: no unit column"
done

check_report test_schema
