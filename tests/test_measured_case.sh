#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_measured_case.sh — the measured reference case end to end (issue 14): the history of
# cases/excavator-measured.csv (three of the working-cycle model's cycles plus the offsets and
# noise of tests/measured_case.py) is
#   1. read from CSV (cases/excavator-measured.xml) and from HDF5 (the same columns written
#      by measured_h5gen into one float64 dataset each): the two runs give the same numbers;
#   2. compared with the computed cycle of cases/excavator-working-cycle.xml (150 cycles an
#      hour there, 50 records of 3 cycles here): equal within the noise, the tolerances
#      derived below from the offsets and noise the generator added (not from a run);
#   3. checked to say "measured" with the file and its SHA-256 in the JSON and the report.
# usage: test_measured_case.sh path/to/slewlife path/to/measured_h5gen   (from the source folder)
set -u
SL=$1
GEN=$2
. "$(dirname "$0")/check.sh"

"$SL" run cases/excavator-working-cycle.xml -o "$T/computed/c.pdf" >/dev/null 2>"$T/err" && ok ||
  { bad "the computed case did not run"; cat "$T/err" >&2; }
# the measured case ends "not verified" (exit 1): a load-measuring ring gives no slew torque, so
# the bolts' slip (VDI 2230 R12, Fr and the turning torque through friction) cannot be made
"$SL" run cases/excavator-measured.xml -o "$T/csv/m.pdf" >/dev/null 2>"$T/err"; [ $? -le 1 ] && ok ||
  { bad "the measured case (CSV) did not run"; cat "$T/err" >&2; }
"$GEN" "$T/excavator-measured.h5" cases/excavator-measured.csv time:s Fa:kN Fr:kN M:kN·m psi:deg slew:deg 2>"$T/err" &&
  ok || { bad "measured_h5gen failed"; cat "$T/err" >&2; }
# the same case reading the HDF5 file: the units now come from the datasets' attributes
sed -e "s|file=\"excavator-measured.csv\" format=\"csv\"|file=\"$T/excavator-measured.h5\" format=\"hdf5\"|" \
    -e '/<column /s| unit="[^"]*"||' -e "s|\"../standards/|\"$(pwd)/standards/|" \
    cases/excavator-measured.xml > "$T/excavator-measured-h5.xml"
grep -q 'format="hdf5"' "$T/excavator-measured-h5.xml" && ok || bad "the HDF5 copy of the case was not made"
"$SL" run "$T/excavator-measured-h5.xml" -o "$T/h5/m.pdf" >/dev/null 2>"$T/err"; [ $? -le 1 ] && ok ||
  { bad "the measured case (HDF5) did not run"; cat "$T/err" >&2; }

python3 - "$T" <<'PY' && ok || bad "the measured results do not match (see above)"
import hashlib, json, sys
t = sys.argv[1]
c = json.load(open(t + "/computed/c.json"))
m = json.load(open(t + "/csv/m.json"))
h = json.load(open(t + "/h5/m.json"))
fails = []
def check(ok, what):
    if not ok:
        fails.append(what)

# 1. CSV and HDF5: the same doubles in, the same results out (every candidate, bit for bit)
check(m["candidates"] == h["candidates"], "CSV and HDF5 runs differ in the candidates")
check(m["cycles"][0]["extremes"] == h["cycles"][0]["extremes"], "CSV and HDF5 runs differ in the extremes")
check(m["structure_checks"] == h["structure_checks"], "CSV and HDF5 runs differ in the structure checks")

# 3. the marks: measured, the file, its SHA-256 (hashlib's, a second implementation)
mm = m["cycles"][0].get("measured", {})
sha = hashlib.sha256(open("cases/excavator-measured.csv", "rb").read()).hexdigest()
check(mm.get("file") == "excavator-measured.csv" and mm.get("format") == "csv", "JSON: measured file %r" % mm)
check(mm.get("sha256") == sha, "JSON: sha256 %s, hashlib %s" % (mm.get("sha256"), sha))
check(h["cycles"][0]["measured"]["format"] == "hdf5", "JSON: the HDF5 run does not say hdf5")
check(set(mm.get("not_measured", [])) == {"FW", "Q1", "Q2", "Q3", "Q4"}, "JSON: not_measured %r" % mm.get("not_measured"))
check("FW" not in m["cycles"][0]["extremes"], "JSON: FW is listed though not measured")

# 2. measured against computed.  The generator added offsets o and Gaussian noise s:
#    Fa o 0.6 s 0.4 kN, Fr o 0.3 s 0.2 kN, M o 1.2 s 0.8 kN m (psi s 0.5 deg, q1 a 16-bit encoder).
#    A peak over 5401 samples moves by the offset plus at most ~4 s (P(|z| > 4) = 6e-5 a
#    sample, 0.3 over the record): bound o + 5 s.
bound = {"Fa": 600 + 5 * 400, "Fr": 300 + 5 * 200, "M": 1200 + 5 * 800}
ec, em = c["cycles"][0]["extremes"], m["cycles"][0]["extremes"]
for s, b in bound.items():
    for q in ("min", "max"):
        d = abs(em[s][q]["value"] - ec[s][q]["value"])
        check(d <= b, "%s %s: measured %g, computed %g, |difference| %g > %g" % (s, q, em[s][q]["value"], ec[s][q]["value"], d, b))
def rel(a, b):
    return abs(a - b) / abs(b)
#    Static safety C0a/P0 at the worst sample: P0 = |Fa| + 4.37 M/Dpw + 3.44 Fr moves by the
#    offsets plus the largest noise, (0.6 + 5*0.4)/107 = 2.4 % of Fa and (1.2 + 5*0.8)/202 =
#    2.6 % of M at the peak: within 3 %.
#    Equivalent load Pe = (integral P^3 dtheta / integral dtheta)^(1/3): the offsets raise P
#    by their share of it, at most 0.6/69 = 0.9 % (Fa) and 1.2/73 kN m = 1.6 % where M is
#    least; the noise averages out (it adds 3 s^2/P^2 < 1e-4 to the mean of P^3): within 2 %.
#    Rating life L10 = (Ca/Pe)^3 / rate: three times that, within 6 %.
#    Revolutions: |dq1| summed; the encoder's rounding (half a count of 360/65536 deg at each
#    of 6 reversals in 270 deg of travel) is 1e-5: within 1e-4.
#    Detail damage (Miner, FAT 71, m = 3 on the ranges of M): the offset cancels in a range;
#    the noise widens the largest ranges by up to 2 * 5 s = 8 kN m of ~200 (4 %): within
#    3 * 4 % = 12 %.
#    (The oscillation count of q1 is not compared: the rainflow's repeated-residue closure
#    counts 5 cycles in 0-90-0-90-0-90-0, where the history has 3; reported, not this change.)
for a, b in zip(m["candidates"], c["candidates"]):
    n = a["name"]
    check(a["name"] == b["name"], "candidate order")
    for key, tol in (("static_safety", 0.03), ("equivalent_load", 0.02), ("L10_life", 0.06),
                     ("Lnm_life", 0.06), ("revolution_rate", 1e-4)):
        r = rel(a[key]["value"], b[key]["value"])
        check(r <= tol, "%s %s: measured %g, computed %g: %.3g %% > %.3g %%" % (n, key, a[key]["value"], b[key]["value"], 100 * r, 100 * tol))
    check(a["pass"] == b["pass"], "%s: pass %s measured, %s computed" % (n, a["pass"], b["pass"]))
# the same choice; the measured one "not verified" where the computed one passes: its only open
# checks are the bolts' slip, for want of the slew torque
check(m["chosen_bearing"] == c["chosen_bearing"] and c["verdict"] == "pass" and m["verdict"] == "not verified",
      "verdict %s %s, computed %s %s" % (m["verdict"], m["chosen_bearing"], c["verdict"], c["chosen_bearing"]))
for a in m["candidates"]:
    check([k["id"] for k in a["checks"] if k.get("not_verified")] == ["bolt_slip"],
          "%s: not verified %s" % (a["name"], [k["id"] for k in a["checks"] if k.get("not_verified")]))
dm, dc = m["structure_checks"][0]["value"]["value"], c["structure_checks"][0]["value"]["value"]
check(rel(dm, dc) <= 0.12, "detail damage: measured %g, computed %g" % (dm, dc))
for f in fails:
    print("FAIL: " + f, file=sys.stderr)
sys.exit(1 if fails else 0)
PY

# a noise-free history with every signal the checks read (the ring load lambda1..5, q1, qd1
# and the slew torque Q1 of the 22 t case's computed cycle, in one file) gives the computed
# cycle's figures to round-off (a second formulation of the same numbers: the loads CSV's
# shortest round-trip text reads back to the same doubles); without Q1 the turning torque and
# the gear check say "not computed" instead of a zero torque, and the gear checks are not
# verified (null figures, never a pass: test_not_verified.sh)
mkdir -p "$T/g"
"$SL" run cases/excavator-22t-maker.xml -o "$T/g/g.pdf" >/dev/null 2>"$T/err"; got=$?  # 1: its gear fails, all written
[ "$got" -le 1 ] && ok || { bad "the 22 t case did not run: exit $got"; cat "$T/err" >&2; }
python3 - "$T" "$(pwd)" <<'PY' && ok || bad "the 22 t case's measured copies could not be made"
import sys
t, src = sys.argv[1], sys.argv[2]
loads = open(t + "/g/g-truck-loading-loads.csv").read().splitlines()
drives = open(t + "/g/g-truck-loading-drives.csv").read().splitlines()
with open(t + "/g/joined.csv", "w") as f:
    for a, b in zip(loads, drives):
        f.write(a + "," + b.split(",")[1] + "\n")  # the loads and Q1
case = open(src + "/cases/excavator-22t-maker.xml").read().replace('"../standards/', '"' + src + '/standards/')
a, b = case.index('  <cycle name="truck-loading"'), case.index("</cycle>") + len("</cycle>")
cols = "".join('<column quantity="%s" name="%s"/>' % (q, q) for q in
               ("t", "lambda1", "lambda2", "lambda3", "lambda4", "lambda5", "q1", "qd1"))
for name, extra in (("with-q1", '<column quantity="Q1" name="Q1"/>'), ("without-q1", "")):
    m = '  <cycle name="truck-loading"><measured file="joined.csv">%s%s</measured></cycle>' % (cols, extra)
    open(t + "/g/" + name + ".xml", "w").write(case[:a] + m + case[b:])
PY
for v in with-q1 without-q1; do
  "$SL" run "$T/g/$v.xml" -o "$T/g/$v/m.pdf" >/dev/null 2>"$T/err"; got=$?
  [ "$got" -le 1 ] && ok || { bad "the 22 t case measured $v did not run: exit $got"; cat "$T/err" >&2; }
done
python3 - "$T" <<'PY' && ok || bad "the noise-free measured 22 t case does not reproduce the computed one"
import json, sys
t = sys.argv[1]
c, w, o = (json.load(open(t + f)) for f in ("/g/g.json", "/g/with-q1/m.json", "/g/without-q1/m.json"))
fails = []
def gear(cand):
    return [k["value"]["value"] for k in cand["checks"] if k["id"] == "gear_tangential_force"]
for a, b, n in zip(w["candidates"], c["candidates"], o["candidates"]):
    for key in ("static_safety", "equivalent_load", "L10_life", "revolution_rate"):
        if abs(a[key]["value"] - b[key]["value"]) > 1e-12 * abs(b[key]["value"]):
            fails.append("%s %s: measured %r, computed %r" % (a["name"], key, a[key]["value"], b[key]["value"]))
    g, gc = gear(a), gear(b)
    if not gc or len(g) != 1 or abs(g[0] - gc[0]) > 1e-12 * gc[0]:
        fails.append("%s gear force: measured %r, computed %r" % (a["name"], g, gc))
    nv = [k.get("not_verified", False) for k in n["checks"] if k["id"] == "gear_tangential_force"]
    if gear(n) != [None] or nv != [True] or not any("not computed" in x and "Q1" in x for x in n["notes"]):
        fails.append("%s without Q1: gear check %r, notes %r" % (n["name"], gear(n), n["notes"]))
for f in fails:
    print("FAIL: " + f, file=sys.stderr)
sys.exit(1 if fails else 0)
PY

# the report says measured, with the file and its SHA-256
if command -v pdftotext >/dev/null 2>&1; then
  pdftotext "$T/csv/m.pdf" "$T/m.txt"
  tr '\n' ' ' < "$T/m.txt" | grep -q "measured: excavator-measured.csv (csv), SHA-256 $(sha256sum cases/excavator-measured.csv | cut -c1-40)" &&
    ok || bad "the report does not name the measured file and its SHA-256"
  grep -q "site-record (measured)" "$T/m.txt" && ok || bad "the cycle pages do not say measured"
fi
check_report test_measured_case
