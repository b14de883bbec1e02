#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_sweep.sh — `slewlife sweep`: bad input first (paths that select nothing or no number,
# malformed ranges and counts, studies beyond the bound, a variant that fails validation),
# then the rows of a sweep against separate `slewlife run` calls on hand-edited copies of the
# case (the independent reference: the JSON of those runs), a list and a grid, a tornado,
# a Monte Carlo study, slices that merge into the whole, and --jobs 1 against --jobs 2; the roller
# raceway's rows of a roller case's variants against runs.
# usage: test_sweep.sh path/to/slewlife   (run from the source folder)
set -u
SL=$1
. "$(dirname "$0")/check.sh"
expect_status() { # expected-status description command...
  want=$1; what=$2; shift 2
  "$@" >"$T/out" 2>"$T/err"; got=$?
  if [ "$got" = "$want" ]; then ok; else bad "$what: exit $got, expected $want"; cat "$T/err" >&2; fi
}
mkdir -p "$T/w/cases" "$T/w/standards"
cp cases/excavator-working-cycle.xml "$T/w/cases/"
# the shipped catalogue, raceways given: every row below is compared with a full run, so the
# study's shortcut (only the candidates the choice can fall on get their load distribution,
# run.h) is checked against the run that solves every candidate
ROOT=$(pwd)
cp standards/catalogue-sample.xml "$T/w/standards/catalogue-sample.xml"
cd "$T/w"
CASE=cases/excavator-working-cycle.xml
MASS=/dutycycle/machine/payload/@mass
RATE=//duty/use/@cycles-per-hour
export SOURCE_DATE_EPOCH=1700000000

# ---- bad input: a usage error (exit 2) naming what is wrong, and no output ---------------
expect_status 2 "a path selecting nothing" "$SL" sweep $CASE --vary '/dutycycle/nothing/@x=1:2:3' -o o/bad
expect_message "a path selecting nothing" "'/dutycycle/nothing/@x' selects no node"
expect_status 2 "a non-numeric attribute" "$SL" sweep $CASE --vary '/dutycycle/@name=1:2:2' -o o/bad
expect_message "a non-numeric attribute" "holds 'excavator-working-cycle', not one number"
expect_status 2 "a vector element" "$SL" sweep $CASE --vary '/dutycycle/machine/gravity=1,2' -o o/bad
expect_message "a vector element" "holds '0 0 -9.81', not one number"
expect_status 2 "an element with children" "$SL" sweep $CASE --vary '/dutycycle/machine=1,2' -o o/bad
expect_message "an element with children" "has child elements"
expect_status 2 "an XPath syntax error" "$SL" sweep $CASE --vary '/dutycycle/[[=1:2:2' -o o/bad
expect_message "an XPath syntax error" "not an XPath expression"
expect_status 2 "an XPath that is a number" "$SL" sweep $CASE --vary 'count(//body)=1:2:2' -o o/bad
expect_message "an XPath that is a number" "selects no node"
# (issue 24: numbers the user types are plain decimals: hexadecimal, blanks, inf and nan were read by
# strtod, 0x10:900:2 swept the payload from 16 kg with exit 0, ±0x10 a tornado of 16 %)
for r in '1:2' '1:x:3' '1:2:3:4' '1:2:2.5' '1,,2' 'a,b' '1:2:-3' ':2:3' '0x10:900:2' '800:900:0x2' '800,0X1P4' \
         ' 800,900' '800, 900' '800:900: 2' 'inf,1' '1e400,1'; do
  expect_status 2 "malformed values '$r'" "$SL" sweep $CASE --vary "$MASS=$r" -o o/bad
done
expect_status 2 "no '=' in a parameter" "$SL" sweep $CASE --vary "$MASS" -o o/bad
expect_status 2 "N = 0" "$SL" sweep $CASE --vary "$MASS=1:2:0" -o o/bad
expect_message "N = 0" "whole number >= 1"
# nodes that are no element, attribute or text are refused (issue 24: a namespace node crashed it)
for x in '//namespace::*' '//comment()' '/'; do
  expect_status 2 "--vary $x" "$SL" sweep $CASE --vary "$x=1:2:2" -o o/bad
  grep -q "neither an attribute, an element nor a text" "$T/err" && ok || bad "--vary $x: no reason given"
done
expect_status 2 "N beyond the bound" "$SL" sweep $CASE --vary "$MASS=1:2:100001" -o o/bad
expect_message "N beyond the bound" "at most 100000 variants"
expect_status 2 "a grid beyond the bound" "$SL" sweep $CASE --vary "$MASS=1:2:400" --vary "$RATE=1:2:400" -o o/bad
expect_message "a grid beyond the bound" "more than 100000 variants"
expect_status 2 "--mc 0" "$SL" sweep $CASE --dist "$MASS=uniform:800:1000" --mc 0 -o o/bad
expect_status 2 "--mc beyond the bound" "$SL" sweep $CASE --dist "$MASS=uniform:800:1000" --mc 100001 -o o/bad
expect_message "--mc beyond the bound" "1 to 100000"
expect_status 2 "a distribution without its parameters" "$SL" sweep $CASE --dist "$MASS=normal:900" --mc 5 -o o/bad
expect_status 2 "an unknown distribution" "$SL" sweep $CASE --dist "$MASS=cauchy:900:1" --mc 5 -o o/bad
expect_status 2 "a uniform with LO >= HI" "$SL" sweep $CASE --dist "$MASS=uniform:9:1" --mc 5 -o o/bad
expect_status 2 "a tornado of 0 %" "$SL" sweep $CASE --tornado "$MASS=±0" -o o/bad
expect_status 2 "a tornado of 100 %" "$SL" sweep $CASE --tornado "$MASS=100" -o o/bad
expect_status 2 "a tornado of 0x10 %" "$SL" sweep $CASE --tornado "$MASS=±0x10" -o o/bad
expect_status 2 "a normal of SD 0x10" "$SL" sweep $CASE --dist "$MASS=normal:900:0x10" --mc 5 -o o/bad
expect_status 2 "a tornado of a zero value" "$SL" sweep $CASE --tornado '//body[@name="boom"]/next-joint/@angle=10' -o o/bad
expect_message "a tornado of a zero value" "moves nothing"
expect_status 2 "--vary with --tornado" "$SL" sweep $CASE --vary "$MASS=1,2" --tornado "$RATE=10" -o o/bad
expect_status 2 "--mc with --vary" "$SL" sweep $CASE --vary "$MASS=1,2" --mc 5 -o o/bad
expect_status 2 "two parameters on one node" "$SL" sweep $CASE --vary "$MASS=1,2" --vary '//payload/@mass=3,4' -o o/bad
expect_message "two parameters on one node" "selects too"
# an element and its text are one value (issue 24's adversarial test: setting the element freed the
# text node the second parameter then wrote into, a use-after-free; the CSV listed values never used)
POLY='//joint[@body="stick"]/polynomial'
expect_status 2 "an element and its text" "$SL" sweep $CASE --vary "$POLY=0.3,0.5" --vary "$POLY/text()=0.1,0.2" -o o/bad
expect_message "an element and its text" "selects too"
expect_status 2 "an element and its text in one path" "$SL" sweep $CASE --vary "$POLY | $POLY/text()=0.3,0.5" -o o/bad
expect_message "an element and its text in one path" "selects one value twice"
expect_status 2 "no parameter" "$SL" sweep $CASE -o o/bad
expect_status 2 "--slice 2/2" "$SL" sweep $CASE --vary "$MASS=1,2" --slice 2/2 -o o/bad
expect_status 2 "--slice x" "$SL" sweep $CASE --vary "$MASS=1,2" --slice x -o o/bad
expect_status 2 "--jobs 0" "$SL" sweep $CASE --vary "$MASS=1,2" --jobs 0 -o o/bad
expect_status 2 "-o -" "$SL" sweep $CASE --vary "$MASS=1,2" -o -
expect_status 2 "two cases" "$SL" sweep $CASE $CASE --vary "$MASS=1,2" -o o/bad
expect_status 2 "an invalid case" "$SL" sweep standards/catalogue-sample.xml --vary "$MASS=1,2" -o o/bad
[ ! -e o ] && ok || bad "a refused study wrote outputs"
# no output may overwrite an input: the case's catalogue as BASE-sweep.csv
cp standards/catalogue-sample.xml catalogue.orig
ln -s catalogue-sample.xml standards/c-sweep.csv
expect_status 2 "an output onto the catalogue" "$SL" sweep $CASE --vary "$MASS=900" -o standards/c
expect_message "an output onto the catalogue" "overwrite the input"
cmp -s standards/catalogue-sample.xml catalogue.orig && ok || bad "the catalogue was overwritten"
rm standards/c-sweep.csv

# a variant that fails validation is a row with its error, not a failed study: a negative
# mass and one beyond the loader's 1e7 kg are refused by the loader, 900 kg runs
expect_status 0 "variants that fail validation" "$SL" sweep $CASE --vary "$MASS=-1,900,2e7" -o o/v -q
python3 - o/v-sweep.csv <<'EOF' && ok || bad "variants that fail validation: rows"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [r["status"] for r in rows] == ["error", "ok", "error"], [r["status"] for r in rows]
assert "mass" in rows[0]["error"] and "mass" in rows[2]["error"], rows[0]["error"]
assert rows[0]["Lnm_s"] == "" and rows[1]["Lnm_s"] != ""
EOF
# each refusal is the loader's for that edit of the file (a variant is its values written into the
# study's parsed case, whose document is loaded as it is, sweep.h): the line and the words a run of
# a hand-edited copy names (its stderr FILE:LINE: error: MESSAGE against the row's "line LINE: MESSAGE")
for vm in 0:-1 2:2e7; do # the variant and its mass
  v=${vm%%:*}; m=${vm#*:}
  sed -e "s/<payload name=\"soil\" body=\"bucket\" mass=\"900\">/<payload name=\"soil\" body=\"bucket\" mass=\"$m\">/" \
    $CASE >cases/refused.xml
  "$SL" run cases/refused.xml -o o/refused.pdf >/dev/null 2>"$T/err"
  python3 - o/v-sweep.csv "$T/err" "$v" <<'EOF' && ok || bad "the refusal of $m kg is not the loader's of an edited copy"
import csv, re, sys
rows = list(csv.DictReader(open(sys.argv[1])))
run = re.search(r"cases/refused\.xml:(\d+): error: (.*)", open(sys.argv[2]).read())
assert run, open(sys.argv[2]).read()
want = "line %s: %s" % (run.group(1), run.group(2).strip())
got = rows[int(sys.argv[3])]["error"]
assert got == want, (got, want)
EOF
done

# ---- rows against separate runs of hand-edited copies ------------------------------------
# the payload mass 900 -> 600 and 1250 kg, and the cycle rate 150 -> 100 / h, by sed
edit() { # mass rate file
  sed -e "s/<payload name=\"soil\" body=\"bucket\" mass=\"900\">/<payload name=\"soil\" body=\"bucket\" mass=\"$1\">/" \
      -e "s/cycles-per-hour=\"150\"/cycles-per-hour=\"$2\"/" $CASE >"$3"
  grep -q "mass=\"$1\">" "$3" && grep -q "cycles-per-hour=\"$2\"" "$3" || bad "edit: $3 was not edited"
}
edit 600 150 cases/m600.xml
edit 1250 150 cases/m1250.xml
edit 600 100 cases/m600r100.xml
edit 1250 100 cases/m1250r100.xml
for c in m600 m1250 m600r100 m1250r100; do
  "$SL" run -q cases/$c.xml -o ref/$c.pdf --json ref/$c.json || bad "run of the edited copy $c"
done
"$SL" run -q $CASE -o ref/base.pdf --json ref/base.json || bad "run of the case"
# compare: the row of the sweep CSV whose parameters are given, with the JSON of a run
cat >compare.py <<'EOF'
import csv, json, math, re, sys
# usage: compare.py SWEEP.csv RUN.json COLUMN=VALUE...: the row with those values agrees
# with the run: the chosen bearing, every check of the shown candidate (value and
# utilisation), the life, the static safety, the structure's checks, the peaks
rows = list(csv.DictReader(open(sys.argv[1])))
# a parameter is named by its XPath: its column from the sidecar BASE-sweep-parameters.csv
side = {r["path"]: r["column"] for r in csv.DictReader(open(sys.argv[1].replace("-sweep.csv", "-sweep-parameters.csv")))}
want = dict(a.split("=", 1) for a in sys.argv[3:])
want = {side.get(k, k): v for k, v in want.items()}
row = [r for r in rows if all(float(r[k]) == float(v) for k, v in want.items())]
assert len(row) == 1, "%d rows with %s" % (len(row), want)
row = row[0]
run = json.load(open(sys.argv[2]))
def close(a, b, what):  # the JSON and the CSV both SI (lives in seconds): the same figure, a distribution's
    # within the study's screen's bound (raceway_pass.h SL_RACEWAY_PASS_SCREEN_BOUND, 1e-9 relative)
    assert math.isclose(a, b, rel_tol=1e-9, abs_tol=0.0), "%s: %r against %r" % (what, a, b)
chosen = run["chosen_bearing"]
assert row["chosen"] == (chosen if chosen else "none"), (row["chosen"], chosen)
cand = [c for c in run["candidates"] if c["name"] == row["shown"]]
assert len(cand) == 1, row["shown"]
suffix = {"1": "", "N m": "_Nm", "1/s": "_1_s"}  # the CSV's NAME_UNIT of the JSON's unit
checks = cand[0]["checks"] + run.get("structure_checks", [])
ids = [c["id"] for c in checks]
for c in checks:
    label = c["id"] if ids.count(c["id"]) == 1 else re.sub("[^A-Za-z0-9]+", "_", c["id"] + " " + c["name"]).strip("_")
    unit = c["value"]["unit"]
    if c["value"]["value"] is None:  # not verified (a roller raceway's case depth): no figure in either
        assert row[label + "_value" + suffix.get(unit, "_" + unit)] == row[label + "_utilisation"] == "", label
        continue
    close(float(row[label + "_value" + suffix.get(unit, "_" + unit)]), c["value"]["value"], label)
    close(float(row[label + "_utilisation"]), c["utilisation"]["value"], label + " utilisation")
    assert row["pass"] in "01"
close(float(row["Lnm_s"]), cand[0]["Lnm_life"]["value"], "Lnm")
close(float(row["L10_s"]), cand[0]["L10_life"]["value"], "L10")
def verdict_safety(c):  # the static safety the verdict takes: the distribution's, where a raceway is given
    rp = [k for k in c["checks"] if k["id"] == "raceway_pressure"]
    return rp[0]["value"]["value"] if rp else c["static_safety"]["value"]
close(float(row["static_safety"]), verdict_safety(cand[0]), "static safety")
own = [c for c in run["candidates"] if c["name"] == row["case_bearing"]]
assert len(own) == 1, row["case_bearing"]
close(float(row["case_bearing_Lnm_s"]), own[0]["Lnm_life"]["value"], "the case bearing's Lnm")
close(float(row["case_bearing_static_safety"]), verdict_safety(own[0]), "the case bearing's static safety")
# the sweep's verdict is the run's, in its words; pass only when that is "pass": a "not verified"
# (the chosen one has a check it could not make, a roller raceway's case depth) is never a pass
assert row["verdict"] == run["verdict"], (row["verdict"], run["verdict"])
assert row["pass"] == ("1" if run["verdict"] == "pass" else "0"), (row["pass"], run["verdict"])
for sig, col in (("Fa", "Fa_peak_N"), ("Fr", "Fr_peak_N"), ("M", "M_peak_Nm")):
    peak = max(max(abs(c["extremes"][sig]["min"]["value"]), abs(c["extremes"][sig]["max"]["value"])) for c in run["cycles"])
    close(float(row[col]), peak, sig + " peak")
EOF
expect_status 0 "a range sweep" "$SL" sweep $CASE --vary "$MASS=600:1250:3" -o o/r
python3 - o/r-sweep.csv <<'EOF' && ok || bad "range: the values, both ends exact"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [r["payload_mass_kg"] for r in rows] == ["600", "925", "1250"], rows
assert [r["variant"] for r in rows] == ["0", "1", "2"]
EOF
python3 compare.py o/r-sweep.csv ref/m600.json "$MASS=600" && ok || bad "range row 600 kg against its run"
python3 compare.py o/r-sweep.csv ref/m1250.json "$MASS=1250" && ok || bad "range row 1250 kg against its run"
# a row of the sweep is not the case's own run: the reference can tell them apart
python3 compare.py o/r-sweep.csv ref/base.json "$MASS=600" 2>/dev/null && bad "the comparison cannot fail" || ok
[ -s o/r-sweep.pdf ] && head -c 5 o/r-sweep.pdf | grep -q '%PDF-' && ok || bad "range: no PDF"

# a list and a grid: the last --vary fastest
expect_status 0 "a grid of two lists" "$SL" sweep $CASE --vary "$MASS=600,1250" --vary "$RATE=100,150" -o o/g
python3 - o/g-sweep.csv <<'EOF' && ok || bad "grid: the order of the variants"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
got = [(r["payload_mass_kg"], r["use_cycles_per_hour_1_h"]) for r in rows]
assert got == [("600", "100"), ("600", "150"), ("1250", "100"), ("1250", "150")], got
EOF
python3 compare.py o/g-sweep.csv ref/m600r100.json "$MASS=600" "$RATE=100" && ok || bad "grid row 600 kg, 100/h"
python3 compare.py o/g-sweep.csv ref/m1250r100.json "$MASS=1250" "$RATE=100" && ok || bad "grid row 1250 kg, 100/h"
python3 compare.py o/g-sweep.csv ref/m1250.json "$MASS=1250" "$RATE=150" && ok || bad "grid row 1250 kg, 150/h"
python3 compare.py o/g-sweep.csv ref/base.json "$MASS=1250" "$RATE=150" 2>/dev/null && bad "grid: the comparison cannot fail" || ok
# the tornado's base variant is the case itself
expect_status 0 "a tornado" "$SL" sweep $CASE --tornado "$MASS=±20" --tornado "$RATE=+-20" -o o/t
python3 compare.py o/t-sweep.csv ref/base.json "variant=0" && ok || bad "tornado: variant 0 against the case's run"
# Hand calculation: the rating life in hours is L10 revolutions / revolutions per hour
# (ISO 281 eq. 1 over a rate; sizing.h), and revolutions per hour are cycles per hour times
# the revolutions of one cycle, so for one bearing L ~ 1 / rate: d ln L / d ln rate = -1
# exactly, also as the central difference ln(L(1.2 n) / L(0.8 n)) / ln(1.2 / 0.8); the
# static safety does not depend on the rate: 0.  The payload moves the loads: life and
# safety fall with it (negative elasticities).  The base life is the case's run.
python3 - o/t-tornado.csv ref/base.json <<'EOF' && ok || bad "tornado: elasticities against the hand calculation"
import csv, json, math, sys
rows = {r["parameter"]: r for r in csv.DictReader(open(sys.argv[1]))}
run = json.load(open(sys.argv[2]))
rate, mass = rows["use_cycles_per_hour_1_h"], rows["payload_mass_kg"]
assert rate["unit"] == "1/h" and mass["unit"] == "kg", (rate["unit"], mass["unit"])
assert float(rate["low"]) == 120 and float(rate["high"]) == 180, rate
assert float(mass["low"]) == 720 and float(mass["high"]) == 1080, mass
assert abs(float(rate["life_elasticity"]) + 1.0) < 1e-9, rate["life_elasticity"]
assert float(rate["safety_elasticity"]) == 0.0, rate["safety_elasticity"]
assert float(mass["life_elasticity"]) < 0 and float(mass["safety_elasticity"]) < 0, mass
cand = [c for c in run["candidates"] if c["name"] == run["chosen_bearing"]][0]
assert math.isclose(float(rate["Lnm_base_s"]), cand["Lnm_life"]["value"], rel_tol=1e-13)
# the elasticity from the table's own lives (the definition, a second formulation)
e = math.log(float(mass["Lnm_high_s"]) / float(mass["Lnm_low_s"])) / math.log(1080 / 720)
assert math.isclose(e, float(mass["life_elasticity"]), rel_tol=1e-12), (e, mass["life_elasticity"])
EOF

# ---- Monte Carlo -------------------------------------------------------------------------
# the target years uniform on [10, 30]: the life of the case's bearing does not depend on the
# target, so it misses when 1500 h/year * years > L, i.e. P = (30 - L/1500) / 20 with L the
# case's Lnm (its run's JSON); MC samples (400; the sanitizer build runs 100,
# SLEWLIFE_TEST_MC: the same code at a quarter of the cost): within 4 standard errors sqrt(P(1-P)/MC)
MC=${SLEWLIFE_TEST_MC:-400}
expect_status 0 "a Monte Carlo study" "$SL" sweep $CASE --dist '//duty/@target-years=uniform:10:30' --mc $MC --seed 11 -o o/m
python3 - o/m-mc.csv o/m-sweep.csv ref/base.json "$MC" <<'EOF' && ok || bad "Monte Carlo: the probability of a miss"
import csv, json, math, sys
mc = list(csv.DictReader(open(sys.argv[1])))[0]
rows = list(csv.DictReader(open(sys.argv[2])))
run = json.load(open(sys.argv[3]))
L = [c for c in run["candidates"] if c["name"] == run["chosen_bearing"]][0]["Lnm_life"]["value"] / 3600.0
p = (30 - L / 1500) / 20
assert 0 < p < 1, (L, p)  # the range must hold the life for the test to mean something
n = int(mc["samples"])
assert n == int(sys.argv[4]) and mc["failed"] == "0", mc
assert abs(float(mc["p_miss"]) - p) < 4 * math.sqrt(p * (1 - p) / n), (mc["p_miss"], p)
years = [float(r["duty_target_years_years"]) for r in rows]
assert all(10 <= y <= 30 for y in years) and len(set(years)) == n
misses = sum(1500 * y > L for y in years)
assert misses == int(mc["misses"]), (misses, mc["misses"])
# the Wilson score interval (Wilson 1927; Agresti & Coull 1998 eq. 2), written out here
z = 1.959963984540054; ph = misses / n; d = 1 + z * z / n
c = (ph + z * z / (2 * n)) / d; h = z / d * math.sqrt(ph * (1 - ph) / n + z * z / (4 * n * n))
assert math.isclose(float(mc["p_miss_lo95"]), c - h, rel_tol=1e-12) and math.isclose(float(mc["p_miss_hi95"]), c + h, rel_tol=1e-12)
EOF
"$SL" sweep -q $CASE --dist '//duty/@target-years=uniform:10:30' --mc $MC --seed 11 -o o/m2 --jobs 1
cmp -s o/m-sweep.csv o/m2-sweep.csv && ok || bad "Monte Carlo: the same seed, other rows"
"$SL" sweep -q $CASE --dist '//duty/@target-years=uniform:5:20' --mc $MC --seed 12 -o o/m3
cmp -s o/m-sweep.csv o/m3-sweep.csv && bad "Monte Carlo: another seed, the same rows" || ok
# a normal distribution: the sample mean and sd within 4 standard errors of 900 and 100; 200
# samples (the sanitizer build the MC samples, 100: each variant a full solve of the same code;
# the release build draws all 200), 40 draws against the reference generators below (20)
if [ "$MC" -lt 200 ]; then NMC=$MC; else NMC=200; fi
DRAWS=$((NMC / 5))
"$SL" sweep -q $CASE --dist "$MASS=normal:900:100" --mc $NMC --seed 5 -o o/n
python3 - o/n-sweep.csv "$NMC" <<'EOF' && ok || bad "Monte Carlo: the normal samples"
import csv, statistics, sys
v = [float(r["payload_mass_kg"]) for r in csv.DictReader(open(sys.argv[1]))]
n = int(sys.argv[2])
assert len(v) == n and abs(statistics.mean(v) - 900) < 4 * 100 / n ** 0.5, statistics.mean(v)
assert 80 < statistics.stdev(v) < 120, statistics.stdev(v)  # the sd of a sample of 200: standard error 100 / sqrt(400) = 5 (of 100: 7.1)
EOF

# the draws against a second formulation of the published generators, written out here:
# splitmix64 and xoshiro256** 1.0 (Vigna's reference splitmix64.c, xoshiro256starstar.c;
# sweep.h: variant i seeds from seed ^ splitmix64(i)), u = (x >> 11 + 0.5) 2^-53, the
# triangular by inversion of its CDF, the normal by Box-Muller.  The generator's first
# outputs from the state {1, 2, 3, 4} are checked by hand: rotl(2 * 5, 7) * 9 = 11520, then
# s1 becomes 2 ^ (3 ^ 1) = 0: 0, then rotl(262149 * 5, 7) * 9 = 1509978240.
"$SL" sweep -q $CASE --dist "$MASS=uniform:800:1000" --dist "$RATE=triangular:120:150:200" --mc $DRAWS --seed 42 -o o/u
"$SL" sweep -q $CASE --dist "$MASS=normal:900:100" --mc $DRAWS --seed 42 -o o/nn
python3 - o/u-sweep.csv o/nn-sweep.csv <<'EOF2' && ok || bad "Monte Carlo: the draws against the reference generators"
import csv, math, sys
M = (1 << 64) - 1
def rotl(x, k): return ((x << k) | (x >> (64 - k))) & M
def splitmix(x):
    x = (x + 0x9E3779B97F4A7C15) & M
    z = x
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M
    return x, z ^ (z >> 31)
class Xoshiro:
    def __init__(self, s): self.s = list(s)
    def next(self):
        s = self.s
        r = (rotl((s[1] * 5) & M, 7) * 9) & M
        t = (s[1] << 17) & M
        s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3]; s[2] ^= t; s[3] = rotl(s[3], 45)
        return r
    def u(self): return ((self.next() >> 11) + 0.5) * (1.0 / 9007199254740992.0)
g = Xoshiro([1, 2, 3, 4])
assert [g.next() for _ in range(3)] == [11520, 0, 1509978240]
def stream(seed, i):
    _, z = splitmix(i)
    x, st = seed ^ z, []
    for _ in range(4):
        x, v = splitmix(x)
        st.append(v)
    return Xoshiro(st)
def tri(u, a, c, b):
    return a + math.sqrt(u * (b - a) * (c - a)) if u < (c - a) / (b - a) else b - math.sqrt((1 - u) * (b - a) * (b - c))
for i, r in enumerate(csv.DictReader(open(sys.argv[1]))):
    g = stream(42, i)
    assert float(r["payload_mass_kg"]) == 800 + (1000 - 800) * g.u(), i
    assert float(r["use_cycles_per_hour_1_h"]) == tri(g.u(), 120, 150, 200), i
for i, r in enumerate(csv.DictReader(open(sys.argv[2]))):
    g = stream(42, i)
    u1, u2 = g.u(), g.u()
    z = math.sqrt(-2 * math.log(u1)) * math.cos(2 * math.pi * u2)
    assert math.isclose(float(r["payload_mass_kg"]), 900 + 100 * z, rel_tol=1e-12), i
EOF2

# ---- slices and workers ------------------------------------------------------------------
"$SL" sweep -q $CASE --vary "$MASS=500:1300:7" -o o/whole --jobs 2
for k in 0 1 2; do
  "$SL" sweep -q $CASE --vary "$MASS=500:1300:7" -o o/part-$k --slice $k/3 || bad "slice $k/3"
  [ ! -e o/part-$k-sweep.pdf ] && ok || bad "slice $k/3 wrote a PDF"
done
# the README's recipe: one header, the rows of every slice sorted by variant
{ head -n 1 o/part-0-sweep.csv; tail -q -n +2 o/part-*-sweep.csv | sort -t, -k1,1n; } >o/merged.csv
cmp -s o/merged.csv o/whole-sweep.csv && ok || bad "the slices do not merge into the whole"
[ "$(wc -l <o/part-1-sweep.csv)" = 3 ] && ok || bad "slice 1/3 of 7 variants: 2 rows and the header"
"$SL" sweep -q $CASE --vary "$MASS=500:1300:7" --vary "$RATE=100,200" -o o/j1 --jobs 1
"$SL" sweep -q $CASE --vary "$MASS=500:1300:7" --vary "$RATE=100,200" -o o/j2 --jobs 2
cmp -s o/j1-sweep.csv o/j2-sweep.csv && ok || bad "--jobs 1 and --jobs 2: other CSV bytes"
cmp -s o/j1-sweep.pdf o/j2-sweep.pdf && ok || bad "--jobs 1 and --jobs 2: other PDF bytes (SOURCE_DATE_EPOCH set)"
grep -q "CreationDate (20231114221320Z)" o/j1-sweep.pdf && ok || bad "the PDF's date is not SOURCE_DATE_EPOCH's"

# with the raceways of the shipped catalogue, the variants carry the distribution's checks
mkdir -p rw/cases rw/standards
cp "$CASE" rw/cases/
cp "$ROOT/standards/catalogue-sample.xml" rw/standards/
"$SL" sweep rw/cases/excavator-working-cycle.xml --vary "$MASS=900,1100" -o o/rw -q >/dev/null 2>"$T/err"; got=$?
[ "$got" -le 1 ] && ok || { bad "a sweep with raceways: exit $got"; cat "$T/err" >&2; }
head -1 o/rw-sweep.csv | grep -q "raceway_pressure" && ok || bad "a sweep with raceways lacks the raceway_pressure column"
[ "$(wc -l < o/rw-sweep.csv)" = 3 ] && ok || bad "a sweep of two variants has not two rows"
python3 compare.py o/rw-sweep.csv ref/base.json "$MASS=900" && ok || bad "a sweep with raceways: row 900 kg against its run"
# 2000 kg: SL4P-1250 is chosen (each smaller one fails a check: SL4P-1120 an ellipse over its edge at fs x load) and the case's
# own SL4P-1000 fails its life; the study still
# solves the latter's distribution, whose static safety its columns give
edit 2000 150 cases/m2000.xml
"$SL" run -q cases/m2000.xml -o ref/m2000.pdf --json ref/m2000.json; [ $? -le 1 ] || bad "run of the edited copy m2000"
"$SL" sweep $CASE --vary "$MASS=2000" -o o/heavy -q; [ $? -le 1 ] || bad "a sweep of 2000 kg"
python3 compare.py o/heavy-sweep.csv ref/m2000.json "$MASS=2000" && ok || bad "row 2000 kg (another bearing chosen) against its run"
grep -q ",SL4P-1250,SL4P-1250," o/heavy-sweep.csv && ok || bad "2000 kg: SL4P-1250 is not the chosen bearing"

# roller raceways (issue 26): a variant solves the slice model at every sample as the run does; the
# shown candidate's rows give the roller_rowN columns.  References: the JSON of runs of the case and of
# hand-edited copies (the rows' line load and p_max), by hand from that JSON the row's load safety
# fs (p_lim / p_max)^2 and its life, the row's raceway lives in series with e = 9/8 (Lundberg and
# Palmgren's line-contact exponent; ISO/TS 16281).  The crossed ring as shipped (one row), the
# three-row ring alone (three rows: a catalogue without the crossed ring)
mkdir -p rl/cases rl/standards rl3/cases rl3/standards ref/rl
cp "$ROOT/cases/excavator-40t-roller.xml" rl/cases/
cp "$ROOT/standards/catalogue-sample-roller.xml" rl/standards/
sed 's/<payload name="soil" body="bucket" mass="3600">/<payload name="soil" body="bucket" mass="2800">/' rl/cases/excavator-40t-roller.xml >rl/cases/m2800.xml
grep -q 'mass="2800">' rl/cases/m2800.xml || bad "edit: rl/cases/m2800.xml was not edited"
cp rl/cases/excavator-40t-roller.xml rl3/cases/
python3 - "$ROOT/standards/catalogue-sample-roller.xml" rl3/standards/catalogue-sample-roller.xml <<'EOF2'
import re, sys
text = open(sys.argv[1]).read()
cut = re.sub(r'\n  <bearing name="SLXR-1250".*?</bearing>', "", text, flags=re.S)
assert cut != text and "SL3R-1250" in cut
open(sys.argv[2], "w").write(cut)
EOF2
for c in rl/cases/excavator-40t-roller rl/cases/m2800 rl3/cases/excavator-40t-roller; do
  name=$(echo $c | tr / _)
  "$SL" run -q $c.xml -o ref/rl/$name.pdf --json ref/rl/$name.json; [ $? -le 1 ] || bad "run of $c"
done
"$SL" sweep rl/cases/excavator-40t-roller.xml --vary "$MASS=2800,3600" -o o/rl -q -j 2; [ $? -le 1 ] || bad "a roller sweep"
"$SL" sweep rl3/cases/excavator-40t-roller.xml --vary "$MASS=3600" -o o/rl3 -q; [ $? -le 1 ] || bad "a three-row sweep"
cat >roller_rows.py <<'EOF2'
import csv, json, math, sys
# usage: roller_rows.py SWEEP.csv RUN.json MASS ROWS: the row of that payload has the roller_rowN
# columns of the shown candidate's roller raceway in the run, N = 1..ROWS, and no others
rows = [r for r in csv.DictReader(open(sys.argv[1])) if float(r["payload_mass_kg"]) == float(sys.argv[3])]
assert len(rows) == 1, len(rows)
row, run, n = rows[0], json.load(open(sys.argv[2])), int(sys.argv[4])
cand = [c for c in run["candidates"] if c["name"] == row["shown"]][0]
rr = cand["roller_raceway"]
assert len(rr["rows"]) == n, (len(rr["rows"]), n)
def close(a, b, what):
    assert math.isclose(a, b, rel_tol=1e-12, abs_tol=0.0), "%s: %r against %r" % (what, a, b)
fs, plim = rr["governing"]["factor"]["value"], rr["p_limit"]["value"]
lives = [k["life"]["value"] for k in rr["life"]["raceways"]]
for k in range(1, 4):
    col = "roller_row%d_" % k
    names = [col + "line_load_max_N_m", col + "p_max_Pa", col + "load_safety", col + "life_s"]
    if k > n:
        assert all(row.get(c, "") == "" for c in names), (k, [row.get(c) for c in names])
        continue
    jr = rr["rows"][k - 1]
    close(float(row[names[0]]), jr["line_load_max"]["value"], names[0])
    close(float(row[names[1]]), jr["p_max"]["value"], names[1])
    close(float(row[names[2]]), fs * (plim / jr["p_max"]["value"]) ** 2, names[2])  # by hand
    own = lives if n == 1 else lives[2 * (k - 1):2 * k]  # crossed: the row's four raceways
    close(float(row[names[3]]), sum(l ** (-9.0 / 8.0) for l in own) ** (-8.0 / 9.0), names[3])  # by hand
if n == 1:  # one row: its safety is the raceway_pressure check's
    close(float(row["roller_row1_load_safety"]), float(row["raceway_pressure_value"]), "row 1 against the check")
EOF2
head -1 o/rl-sweep.csv | grep -q "raceway_pressure_value,raceway_pressure_utilisation" && ok || bad "a roller sweep lacks raceway_pressure"
head -1 o/rl-sweep.csv | grep -q "target_s,roller_row1_line_load_max_N_m,roller_row1_p_max_Pa,roller_row1_load_safety,roller_row1_life_s,roller_row2_line_load_max_N_m" \
  && ok || bad "a roller sweep's header lacks the roller rows"
python3 roller_rows.py o/rl-sweep.csv ref/rl/rl_cases_excavator-40t-roller.json 3600 1 && ok || bad "roller rows at 3600 kg against the run"
python3 roller_rows.py o/rl-sweep.csv ref/rl/rl_cases_m2800.json 2800 1 && ok || bad "roller rows at 2800 kg against its run"
python3 roller_rows.py o/rl-sweep.csv ref/rl/rl_cases_excavator-40t-roller.json 2800 1 2>/dev/null && bad "the roller comparison cannot fail" || ok
python3 roller_rows.py o/rl3-sweep.csv ref/rl/rl3_cases_excavator-40t-roller.json 3600 3 && ok || bad "three-row rows against the run"
python3 compare.py o/rl-sweep.csv ref/rl/rl_cases_m2800.json "$MASS=2800" && ok || bad "a roller sweep's row 2800 kg against its run"
python3 compare.py o/rl3-sweep.csv ref/rl/rl3_cases_excavator-40t-roller.json "$MASS=3600" && ok || bad "a three-row sweep against its run"
head -1 o/heavy-sweep.csv | grep -q "roller_row" && bad "a ball case's sweep has roller columns" || ok

# every file the case reads is protected from the study's outputs, its measured history too
# (issue 24): the history named as the sweep's CSV would be is refused and stays as it was
mkdir -p "$T/msw/cases" "$T/msw/standards"
cp "$ROOT/standards/catalogue-sample.xml" "$T/msw/standards/"
sed 's/file="excavator-measured.csv"/file="o-sweep.csv"/' "$ROOT/cases/excavator-measured.xml" > "$T/msw/cases/m.xml"
cp "$ROOT/cases/excavator-measured.csv" "$T/msw/cases/o-sweep.csv"
expect_status 2 "a sweep whose CSV is the measured history" "$SL" sweep "$T/msw/cases/m.xml" \
  --vary '/dutycycle/duty/@hours-per-year=1500' -o "$T/msw/cases/o" -q
cmp -s "$T/msw/cases/o-sweep.csv" "$ROOT/cases/excavator-measured.csv" && ok || bad "a sweep overwrote the measured history"

# a sweep killed outright (SIGKILL) takes its workers with it (issue 24's adversarial test: its two
# workers went on computing their shares, 26 s of 200 variants, a large study for hours)
cd "$ROOT"
"$SL" sweep $CASE -q -j 2 --vary "$MASS=800:900:400" -o "$T/killed/s" & sweep_pid=$!
workers=""
for i in $(seq 1 100); do workers=$(pgrep -P $sweep_pid | tr '\n' ' '); [ -n "$workers" ] && break; sleep 0.1; done
sleep 1; kill -9 $sweep_pid; wait $sweep_pid 2>/dev/null
sleep 3
alive=""
for w in $workers; do
  [ "$(awk '{print $3}' /proc/$w/stat 2>/dev/null)" = R ] || [ "$(awk '{print $3}' /proc/$w/stat 2>/dev/null)" = S ] && alive="$alive $w"
done
[ -n "$workers" ] && [ -z "$alive" ] && ok || bad "a killed sweep's workers ($workers) still run:$alive"
for w in $alive; do kill -9 $w 2>/dev/null; done

check_report test_sweep
