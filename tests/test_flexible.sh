#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_flexible.sh — `slewlife distribution` with a <structure> (flexible rings, ring.h, issue 27):
# bad structures are refused naming the attribute; a case without <structure> has no "flexible"
# key (its JSON as before); a very stiff uniform structure gives the rigid Qmax (within 1e-6, the
# rigid limit); a soft structure between stiff webs raises Qmax above the rigid one and moves it
# to a web; the JSON validates against standards/distribution.schema.json; the exit status comes
# from the flexible solution (a permissible deflection exceeded is exit 1, a generous one exit 0);
# a condensed matrix in the text format equal to a diagonal (each node alone on its spring, its
# compliance 1/k) under a pure axial load gives every ball the same load, and an axial
# displacement of the structures larger than the rigid one by Fa / (Z k sin a)... as the hand
# statics of springs in series say (Q sin a = Fa / Z per ball, the ring's spring 1/k); and the run
# takes the check structure_deflection into its verdict, the raceway checks on the flexible rings;
# a structure on the undercarriage (frame="lower") in a slewing measured history reads its table
# turned by q1: the run's Qmax equals `distribution` of the table turned by hand, whole or split.
# A radial bed (radial-stiffness) lowers a radial load's Qmax below the radially rigid support's (the
# load zone widens, Harris' cos psi_l = e / delta_r at a larger delta_r); bad radial beds are refused.
# usage: test_flexible.sh path/to/slewlife   (run from the source folder)
set -u
SL=$1
. "$(dirname "$0")/check.sh"
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
expect_status() { # expected-status description command...
  want=$1; what=$2; shift 2
  "$@" >"$T/out" 2>"$T/err"; got=$?
  if [ "$got" = "$want" ]; then ok; else bad "$what: exit $got, expected $want"; cat "$T/err" >&2; fi
}
# make CASE STRUCTURE: the working-cycle case with one bearing RACE (Dpw 1250 mm, Z 97, Dw 35 mm)
make_case() {
  race="<bearing name=\"RACE\" type=\"four-point-ball\" pitch-diameter=\"1250\" unit=\"mm\">\
    <geometry element-diameter=\"35\" elements-per-row=\"97\" rows=\"1\" contact-angle=\"45\" unit=\"mm\" angle-unit=\"deg\"/>\
    <raceway conformity-inner=\"0.53\" conformity-outer=\"0.53\" unit=\"mm\" stress-unit=\"MPa\">$2</raceway>\
  </bearing>"
  sed "s|  <candidates catalogue=\"../standards/catalogue-sample.xml\"/>|  $race|" cases/excavator-working-cycle.xml > "$1"
  grep -q 'name="RACE"' "$1" && ok || bad "the test case was not made (the working-cycle case changed?)"
}
LOAD=600e3,20e3,1.2e6
# a ring fixed to the upper carriage turns with the load: it cannot be the rotating ring (the default
# inner), nor can a ring on the undercarriage stand with the load
make_case "$T/bf1.xml" '<structure unit="mm" stress-unit="MPa"><ring side="inner" frame="upper" width="80" height="70" stiffness="2000"/></structure>'
expect_status 2 "the rotating ring on the upper carriage" "$SL" validate "$T/bf1.xml"
expect_message "the rotating ring on the upper carriage" "set rotating-ring to the ring on the undercarriage"
make_case "$T/bf2.xml" '<structure unit="mm" stress-unit="MPa"><ring side="outer" frame="lower" width="80" height="70" stiffness="2000"/></structure>'
expect_status 2 "the standing ring on the undercarriage" "$SL" validate "$T/bf2.xml"

# ---- bad input first ------------------------------------------------------------------------
make_case "$T/b1.xml" '<structure unit="mm"><ring side="inner" width="80" height="70"/></structure>'
expect_status 2 "no stiffness" "$SL" distribution "$T/b1.xml" --load $LOAD
grep -q "ring\[inner\]@stiffness" "$T/err" && ok || bad "no stiffness: $(cat "$T/err")"
make_case "$T/b2.xml" '<structure unit="mm" stress-unit="MPa"><ring side="inner" width="80" stiffness="2000"/></structure>'
expect_status 2 "width without height" "$SL" distribution "$T/b2.xml" --load $LOAD
grep -q "width and height" "$T/err" && ok || bad "width alone: $(cat "$T/err")"
make_case "$T/b3.xml" '<structure unit="mm" stress-unit="MPa"><ring side="inner" width="80" height="70" stiffness="0.0001"/></structure>'
expect_status 2 "stiffness out of range" "$SL" distribution "$T/b3.xml" --load $LOAD
grep -q "stiffness: .* out of range" "$T/err" && ok || bad "stiffness range: $(cat "$T/err")"
make_case "$T/b4.xml" '<structure unit="mm" stress-unit="MPa"><ring side="inner" width="80" height="70" stiffness="2000"/><ring side="inner" width="80" height="70" stiffness="2000"/></structure>'
expect_status 2 "a ring twice" "$SL" distribution "$T/b4.xml" --load $LOAD
grep -q "given twice" "$T/err" && ok || bad "twice: $(cat "$T/err")"
make_case "$T/b5.xml" '<structure unit="mm" stress-unit="MPa"><ring side="outer" angle-unit="deg" width="80" height="70"><stiffness angle="90" value="2000"/><stiffness angle="45" value="2000"/></ring></structure>'
expect_status 2 "angles descending" "$SL" distribution "$T/b5.xml" --load $LOAD
grep -q "must ascend" "$T/err" && ok || bad "angles: $(cat "$T/err")"
make_case "$T/b6.xml" '<structure unit="mm"><ring side="inner" condensed="missing.txt"/></structure>'
make_case "$T/b7.xml" '<structure unit="mm" stress-unit="MPa"><ring side="inner" frame="side" width="80" height="70" stiffness="2000"/></structure>'
expect_status 2 "an unknown frame" "$SL" distribution "$T/b7.xml" --load $LOAD
grep -q "frame" "$T/err" && ok || bad "frame: $(cat "$T/err")"
# the radial bed (ring.h radial): out of range, on a condensed matrix, i-inplane beside width and height
make_case "$T/b8.xml" '<structure unit="mm" stress-unit="MPa"><ring side="inner" width="80" height="70" stiffness="2000" radial-stiffness="1e-9"/></structure>'
expect_status 2 "radial stiffness out of range" "$SL" distribution "$T/b8.xml" --load $LOAD
grep -q "radial-stiffness: .* out of range" "$T/err" && ok || bad "radial range: $(cat "$T/err")"
make_case "$T/b9.xml" '<structure unit="mm" stress-unit="MPa"><ring side="inner" condensed="missing.txt" radial-stiffness="2000"/></structure>'
expect_status 2 "a radial bed on a condensed matrix" "$SL" distribution "$T/b9.xml" --load $LOAD
grep -q "radial-stiffness, <stiffness> points" "$T/err" && ok || bad "radial condensed: $(cat "$T/err")"
make_case "$T/b10.xml" '<structure unit="mm" stress-unit="MPa"><ring side="inner" width="80" height="70" i-inplane="3e6" stiffness="2000" radial-stiffness="2000"/></structure>'
expect_status 2 "i-inplane with width and height" "$SL" distribution "$T/b10.xml" --load $LOAD
grep -q "i-inplane: give the section" "$T/err" && ok || bad "i-inplane: $(cat "$T/err")"
expect_status 3 "a missing matrix file" "$SL" distribution "$T/b6.xml" --load $LOAD
grep -q "missing.txt" "$T/err" && ok || bad "missing file: $(cat "$T/err")"

# ---- a radial bed: the ring bends in its plane too, the balls' radial forces spread (ring.h radial):
# under a radial load the flexible Qmax falls below the radially rigid support's; a ring given by its
# properties takes i-bending for i-inplane, said once
make_case "$T/rad0.xml" '<structure unit="mm" stress-unit="MPa"><ring side="inner" width="80" height="70" stiffness="1e5"/></structure>'
make_case "$T/rad1.xml" '<structure unit="mm" stress-unit="MPa"><ring side="inner" width="80" height="70" stiffness="1e5" radial-stiffness="500"/></structure>'
expect_status 0 "radially rigid" "$SL" distribution "$T/rad0.xml" --load 50e3,300e3,0 -o "$T/rad0.json"
expect_status 0 "a radial bed" "$SL" distribution "$T/rad1.xml" --load 50e3,300e3,0 -o "$T/rad1.json"
"$PY" - "$T/rad0.json" "$T/rad1.json" <<'PY' && ok || bad "a radial bed does not lower the radial load's Qmax"
import json, sys
a, b = (json.load(open(p))["flexible"]["q_max"]["value"] for p in sys.argv[1:3])
assert b < 0.99 * a, (a, b)
PY
make_case "$T/rad2.xml" '<structure unit="mm" stress-unit="MPa"><ring side="inner" i-bending="3e6" torsion="3e6" stiffness="1e5" radial-stiffness="500"/></structure>'
expect_status 0 "a radial bed, the section's properties" "$SL" distribution -v "$T/rad2.xml" --load 50e3,300e3,0
grep -c "in-plane I taken as its i-bending" "$T/err" | grep -qx 1 && ok || bad "the i-inplane default not said once: $(cat "$T/err")"

# ---- no structure: no "flexible" key --------------------------------------------------------
make_case "$T/rigid.xml" ''
expect_status 0 "rigid" "$SL" distribution "$T/rigid.xml" --load $LOAD -o "$T/rigid.json"
grep -q '"flexible"' "$T/rigid.json" && bad "a rigid case has a flexible key" || ok

# ---- the rigid limit: a very stiff structure, stiff rings ---------------------------------------
make_case "$T/stiff.xml" '<structure stress-unit="MPa"><ring side="inner" i-bending="0.1" torsion="0.1" stiffness="1e10"/><ring side="outer" i-bending="0.1" torsion="0.1" stiffness="1e10"/></structure>'
expect_status 0 "stiff" "$SL" distribution "$T/stiff.xml" --load $LOAD -o "$T/stiff.json"
"$PY" - "$T/stiff.json" <<'PY' && ok || bad "the stiff structure's Qmax is not the rigid one"
import json, sys
d = json.load(open(sys.argv[1])); f = d["flexible"]
assert abs(f["q_max"]["value"] / d["q_max"]["value"] - 1) < 1e-6, (f["q_max"], d["q_max"])
assert f["q_max_index"] == d["q_max_index"] and f["q_max_pair"] == d["q_max_pair"]
assert f["structure_deflection"] == "not verified"
PY

# ---- soft between stiff webs (webs 45 ... 135 and 225 ... 315 deg) -------------------------------
webs='<stiffness angle="0" value="400"/><stiffness angle="30" value="400"/><stiffness angle="45" value="8000"/><stiffness angle="135" value="8000"/><stiffness angle="150" value="400"/><stiffness angle="210" value="400"/><stiffness angle="225" value="8000"/><stiffness angle="315" value="8000"/><stiffness angle="330" value="400"/>'
make_case "$T/webs.xml" "<structure unit=\"mm\" stress-unit=\"MPa\" permissible-deflection=\"0.3\" deflection-source=\"test\"><ring side=\"inner\" width=\"80\" height=\"70\" stiffness=\"2000\"/><ring side=\"outer\" width=\"90\" height=\"70\" angle-unit=\"deg\">$webs</ring></structure>"
expect_status 1 "webs, deflection above 0.3 mm" "$SL" distribution "$T/webs.xml" --load $LOAD -o "$T/webs.json"
grep -q "with this structure: q_max" "$T/err" && ok || bad "no flexible summary: $(cat "$T/err")"
"$PY" - "$T/webs.json" <<'PY' && ok || bad "the soft sectors do not raise Qmax onto a web"
import json, math, sys
d = json.load(open(sys.argv[1])); f = d["flexible"]
assert f["ratio"]["value"] > 1.1, f["ratio"]
psi = abs(math.degrees(f["q_max_psi"]["value"]))
assert 40 <= psi <= 140, psi                        # on a web, not over the soft sector at 0 or 180
assert f["structure_deflection"] == "fail"
assert max(f["deflection_inner"]["value"], f["deflection_outer"]["value"]) > 0.3e-3
PY
"$PY" tests/validate_results.py --strict-selftest standards/distribution.schema.json "$T/webs.json" "$T/stiff.json" \
  "$T/rigid.json" >"$T/val" 2>&1 && ok || { bad "flexible JSON against the schema"; cat "$T/val" >&2; }
sed 's/permissible-deflection="0.3"/permissible-deflection="5"/' "$T/webs.xml" > "$T/webs5.xml"
expect_status 0 "webs, deflection below 5 mm" "$SL" distribution "$T/webs5.xml" --load $LOAD -o "$T/webs5.json"
grep -q '"structure_deflection": "pass"' "$T/webs5.json" && ok || bad "5 mm is not a pass"

# ---- level 2: a diagonal condensed matrix (text format), pure axial load ------------------------
# 97 nodes at the balls' angles, each on a spring k = 1e9 N/m alone: ball j's ring sinks by
# Q_j sin(a_j) / k; every ball carries the same load (the axial symmetry) and the structures'
# axial displacement exceeds the rigid one by exactly Fa / (Z k) (springs in series).
"$PY" - "$T/diag.txt" <<'PY'
import sys
n, k = 97, 1e9
with open(sys.argv[1], "w") as f:
    f.write("# a diagonal condensed matrix, N/m\nnodes %d\n" % n)
    f.write(" ".join("%.12g" % (360.0 * i / n) for i in range(n)) + "\n")
    for i in range(n):
        f.write(" ".join("%.6g" % (k if i == j else 0.0) for j in range(n)) + "\n")
PY
make_case "$T/diag.xml" '<structure><ring side="inner" condensed="diag.txt"/></structure>'
expect_status 0 "condensed diagonal" "$SL" distribution "$T/diag.xml" --load 600e3,0,0 -o "$T/diag.json"
"$PY" - "$T/diag.json" "$T/rigid.xml" "$SL" <<'PY' && ok || bad "the diagonal condensed matrix against springs in series"
import json, subprocess, sys
d = json.load(open(sys.argv[1])); f = d["flexible"]
q = [e["q1"]["value"] for e in f["elements"]]
assert max(q) - min(q) < 1e-6 * max(q), (min(q), max(q))
w = [e["deflection"]["value"] for e in f["elements"]]
# each ring seat: -(Fa / Z) / k, in the opening sense
assert all(abs(x + 600e3 / 97 / 1e9) < 1e-9 * 1e-3 + 1e-6 * abs(x) for x in w), (min(w), max(w))
assert abs(f["deflection_inner"]["value"] - 600e3 / 97 / 1e9) < 1e-6 * 600e3 / 97 / 1e9
assert f["deflection_outer"]["value"] == 0
PY
# ---- the run's verdict with this structure -----------------------------------------------------
# the webs case (permissible 0.3 mm): structure_deflection is a check of the verdict, the raceway
# pressure's basis says the flexible rings, the case without <structure> has neither
"$SL" run "$T/webs.xml" -o "$T/webs-run.pdf" >"$T/out" 2>"$T/err"
[ -s "$T/webs-run.json" ] && ok || { bad "run with a structure wrote no results"; cat "$T/err" >&2; }
"$SL" run "$T/rigid.xml" -o "$T/rigid-run.pdf" >"$T/out" 2>"$T/err"
"$PY" - "$T/webs-run.json" "$T/rigid-run.json" <<'PY' && ok || bad "the run's checks with and without a structure"
import json, sys
def checks(path):
    out = []
    def walk(o):
        if isinstance(o, dict):
            if isinstance(o.get("id"), str) and "basis" in o: out.append(o)
            for v in o.values(): walk(v)
        elif isinstance(o, list):
            for v in o: walk(v)
    walk(json.load(open(path)))
    return out
flex, rigid = checks(sys.argv[1]), checks(sys.argv[2])
sd = [c for c in flex if c["id"] == "structure_deflection"]
assert sd and sd[0]["value"]["unit"] == "m" and sd[0]["limit"]["value"] == 0.3e-3, sd
assert not sd[0]["pass"] and sd[0]["value"]["value"] > 0.3e-3       # the soft sectors sag more
rp = [c for c in flex if c["id"] == "raceway_pressure"]
assert rp and "flexible rings on this structure" in rp[0]["basis"], rp
assert not [c for c in rigid if c["id"] == "structure_deflection"]
assert all("rigid rings" in c["basis"] for c in rigid if c["id"] == "raceway_pressure")
PY
"$PY" tests/validate_results.py --strict-selftest standards/results.schema.json "$T/webs-run.json" >"$T/val" 2>&1 \
  && ok || { bad "the run's results against results.schema.json"; cat "$T/val" >&2; }

# ---- the governing point on the flexible rings: the rigid screen's candidates -------------------
# two load cases on the webs structure: "moment" (Fa 100 kN, M 1000 kNm: its loaded balls over the
# soft sector at 0 deg, the load spreads onto the webs) governs on rigid rings; "axial" (Fa 3200 kN:
# every ball loaded, the load gathers on the webs) has the lower rigid p_max and the higher
# flexible one.  Reference: `distribution` at each load (both orderings); the run with the
# structure must name "axial" as the raceway pressure's governing point, the run without it
# "moment", and say that the structure moved it.
lc='  <load-case name="moment" purpose="test" fstat="1"><loads fa="100" fr="0" m="1000" moment-angle="0" force-unit="kN" moment-unit="kN·m"/></load-case>\
  <load-case name="axial" purpose="test" fstat="1"><loads fa="3200" fr="0" m="0" moment-angle="0" force-unit="kN" moment-unit="kN·m"/></load-case>'
for c in webs rigid; do
  sed "s|^  </cycle>|  </cycle>\\
$lc|" "$T/$c.xml" > "$T/$c-lc.xml"
  grep -q 'name="axial"' "$T/$c-lc.xml" && ok || bad "the load cases were not added to $c.xml"
  "$SL" run "$T/$c-lc.xml" -o "$T/$c-lc.pdf" >"$T/out" 2>"$T/err"
  [ -s "$T/$c-lc.json" ] && ok || { bad "run $c-lc wrote no results"; cat "$T/err" >&2; }
done
"$SL" distribution "$T/webs.xml" --load 100e3,0,1e6 -o "$T/d-moment.json" >"$T/out" 2>"$T/err"
[ -s "$T/d-moment.json" ] && ok || { bad "distribution at load case moment"; cat "$T/err" >&2; }
"$SL" distribution "$T/webs.xml" --load 3200e3,0,0 -o "$T/d-axial.json" >"$T/out" 2>"$T/err"
[ -s "$T/d-axial.json" ] && ok || { bad "distribution at load case axial"; cat "$T/err" >&2; }
"$PY" - "$T/webs-lc.json" "$T/rigid-lc.json" "$T/d-moment.json" "$T/d-axial.json" <<'PY' && ok || bad "the flexible governing point among the rigid screen's candidates"
import json, sys
def pressure(path):
    found = []
    def walk(o):
        if isinstance(o, dict):
            if o.get("id") == "raceway_pressure" and "where" in o: found.append(o)
            for v in o.values(): walk(v)
        elif isinstance(o, list):
            for v in o: walk(v)
    d = json.load(open(path)); walk(d)
    return found[0], d
dm, da = json.load(open(sys.argv[3])), json.load(open(sys.argv[4]))
assert dm["p_max"]["value"] > da["p_max"]["value"]                            # rigid: moment governs
assert da["flexible"]["p_max"]["value"] > dm["flexible"]["p_max"]["value"]    # flexible: axial governs
flex, d = pressure(sys.argv[1])
rigid, _ = pressure(sys.argv[2])
assert rigid["where"] == "load case 'moment'", rigid["where"]
assert flex["where"] == "load case 'axial'", flex["where"]
assert "flexible rings" in flex["basis"]
assert "governed by load case 'axial', not by the rigid rings' load case 'moment'" in json.dumps(d)
PY
# the same in a measured history (one phase): two load bumps, "moment" peaking at t = 1 s (Fa 70 kN,
# M 691 kNm) and "axial" at t = 3 s (Fa 2208 kN), times the duty's fs 1.45 the loads above: the
# run with the structure names the sample at 3 s, the one without it the sample at 1 s
"$PY" - "$T/bumps.csv" <<'PY'
import math, sys
with open(sys.argv[1], "w") as f:
    f.write("time_s,Fa_kN,Fr_kN,M_kNm,psi_deg,slew_deg\n")
    for i in range(400):
        t = i * 0.01
        s = math.sin(math.pi * (t % 2.0) / 2.0) ** 2
        fa, m = (69.0 * s + 1.0, 690.0 * s + 1.0) if t < 2.0 else (2207.0 * s + 1.0, 1.0)
        f.write("%.2f,%.4f,0,%.4f,0,%.3f\n" % (t, fa, m, 22.5 * t))
PY
for c in webs rigid; do
  bearing=$(grep '<bearing name="RACE"' "$T/$c.xml") # make_case's one line
  sed -e "s|  <candidates catalogue=\"../standards/catalogue-sample.xml\"/>|$bearing|" \
      -e 's|file="excavator-measured.csv"|file="bumps.csv"|' cases/excavator-measured.xml > "$T/$c-bumps.xml"
  grep -q 'bumps.csv' "$T/$c-bumps.xml" && grep -q 'name="RACE"' "$T/$c-bumps.xml" && ok ||
    bad "the measured test case was not made (excavator-measured.xml changed?)"
  "$SL" run "$T/$c-bumps.xml" -o "$T/$c-bumps.pdf" >"$T/out" 2>"$T/err"
  [ -s "$T/$c-bumps.json" ] && ok || { bad "run $c-bumps wrote no results"; cat "$T/err" >&2; }
done
"$SL" distribution "$T/webs.xml" --load 101.5e3,0,1.0034e6 -o "$T/b-moment.json" >"$T/out" 2>"$T/err"
"$SL" distribution "$T/webs.xml" --load 3201.6e3,0,1.45e3 -o "$T/b-axial.json" >"$T/out" 2>"$T/err"
[ -s "$T/b-moment.json" ] && [ -s "$T/b-axial.json" ] && ok || { bad "distribution at the bumps' peaks"; cat "$T/err" >&2; }
"$PY" - "$T/webs-bumps.json" "$T/rigid-bumps.json" "$T/b-moment.json" "$T/b-axial.json" <<'PY' && ok || bad "the flexible governing sample of a measured history"
import json, sys
def where(path):
    found = []
    def walk(o):
        if isinstance(o, dict):
            if o.get("id") == "raceway_pressure" and "where" in o: found.append(o["where"])
            for v in o.values(): walk(v)
        elif isinstance(o, list):
            for v in o: walk(v)
    walk(json.load(open(path)))
    return found[0]
dm, da = json.load(open(sys.argv[3])), json.load(open(sys.argv[4]))
assert dm["p_max"]["value"] > da["p_max"]["value"] and da["flexible"]["p_max"]["value"] > dm["flexible"]["p_max"]["value"]
assert where(sys.argv[1]).endswith("t = 3.00 s"), where(sys.argv[1])
assert where(sys.argv[2]).endswith("t = 1.00 s"), where(sys.argv[2])
PY
# the outer ring's structure on the undercarriage (frame="lower"): the history slews by 22.5 deg/s and
# a measured Fa, Fr, M presses the boom's side, so at t = 1 s (q1 = 22.5 deg) the ring reads its
# table 22.5 deg on (ring.h: psi_table = theta - q1).  Reference: `distribution` (the load frame at
# the boom, q1 = 0) of the webs case with the outer table's points turned by -22.5 deg by hand, at
# fs x the bump's load (1.45 x (70 kN, 691 kNm)): the run's flexible Qmax (now governing at t = 1 s,
# a web under the pressed side) equals it to 1e-9; the run's note names the frames
# (the ring on the undercarriage is the one that rotates against the load: rotating-ring="outer")
sed -e 's|<ring side="outer" |<ring side="outer" frame="lower" |' \
    -e 's|<raceway conformity-inner|<raceway rotating-ring="outer" conformity-inner|' "$T/webs-bumps.xml" > "$T/low-bumps.xml"
sed 's|<stiffness angle="0" value="400"/>.*<stiffness angle="330" value="400"/>|<stiffness angle="7.5" value="400"/><stiffness angle="22.5" value="8000"/><stiffness angle="112.5" value="8000"/><stiffness angle="127.5" value="400"/><stiffness angle="187.5" value="400"/><stiffness angle="202.5" value="8000"/><stiffness angle="292.5" value="8000"/><stiffness angle="307.5" value="400"/><stiffness angle="337.5" value="400"/>|' \
  "$T/webs.xml" > "$T/turned.xml"
grep -q 'frame="lower"' "$T/low-bumps.xml" && grep -q 'rotating-ring="outer"' "$T/low-bumps.xml" && grep -q 'angle="7.5"' "$T/turned.xml" && ok || bad "the frame test cases were not made"
"$SL" run "$T/low-bumps.xml" -o "$T/low-bumps.pdf" >"$T/out" 2>"$T/err"
"$SL" distribution "$T/turned.xml" --load 101.5e3,0,1001.95e3 -o "$T/turned.json" >"$T/out" 2>"$T/err"
"$PY" - "$T/low-bumps.json" "$T/turned.json" <<'PY' && ok || bad "the undercarriage's structure turned by q1 in the run"
import json, sys
d = json.load(open(sys.argv[1])); ref = json.load(open(sys.argv[2]))["flexible"]["q_max"]["value"]
g = d["candidates"][0]["raceway"]["governing"]
assert abs(g["q_max"]["value"] / ref - 1) < 1e-9, (g["q_max"], ref)
rp = []
def walk(o):
    if isinstance(o, dict):
        if o.get("id") == "raceway_pressure" and "where" in o: rp.append(o["where"])
        for v in o.values(): walk(v)
    elif isinstance(o, list):
        for v in o: walk(v)
walk(d)
assert rp[0].endswith("t = 1.00 s"), rp
assert "(inner ring: upper carriage, outer ring: undercarriage)" in json.dumps(d)
PY
# ... and split into three pieces (run --state --piece, merge): the candidates travel in the
# states (with their load frames: the undercarriage's structure), the merged outputs are the one
# run's byte for byte
mkdir -p "$T/pm" && cp "$T/low-bumps.xml" "$T/pm/webs-bumps.xml" && cp "$T/bumps.csv" "$T/pm/"
SL=$(cd "$(dirname "$SL")" && pwd)/$(basename "$SL")
(
  cd "$T/pm" || exit 1
  export SOURCE_DATE_EPOCH=1700000000
  CASE=$(pwd -P)/webs-bumps.xml # as the states record it (absolute); the outputs under out/ both times
  "$SL" run "$CASE" -q -o out/r.pdf; [ $? -le 1 ] && mv out ref || exit 1
  for i in 1 2 3; do "$SL" run "$CASE" -q --state=$i.state --piece=$i/3 || exit 1; done
  "$SL" merge -q 3.state 1.state 2.state -o out/r.pdf; [ $? -le 1 ] || exit 1
  diff -r ref out >&2
) && ok || bad "the flexible rings' run split into three pieces differs from the one run"
# ---- the fixing bolts on the flexible rings (ring.h sl_ring_bolt_forces) ------------------------
# RACE bolted (the outer ring, 40 bolts on 1330 mm): without a structure the bolt checks say the
# rigid ring's 4 M / (n Db) - Fa / n; on the webs structure (the outer ring's table) the bolt force
# is the flexible ring's, its basis says so, a note gives its ratio to the rigid ring's at the same
# loads, and the soft sectors raise it (the bolts at the webs carry what the sag leaves: above 1.2
# x); VDI 2230's R8 and R5 follow the larger force.  Reference: the rigid ring's formula by hand
# from the governing loads the run names, and the flexible ring's statics (test_ring.c).
bolts='<bolts count="40" circle-diameter="1330" stress-area="353" property-class="10.9" load-factor="0.3" permissible-force="250" force-unit="kN" unit="mm" area-unit="mm²"/>'
for c in webs rigid; do
  sed "s|</raceway>|</raceway>$bolts|" "$T/$c.xml" > "$T/$c-bolts.xml"
  "$SL" run "$T/$c-bolts.xml" -o "$T/$c-bolts.pdf" >"$T/out" 2>"$T/err"
  [ -s "$T/$c-bolts.json" ] && ok || { bad "the bolted $c run wrote no results"; cat "$T/err" >&2; }
done
"$PY" - "$T/webs-bolts.json" "$T/rigid-bolts.json" <<'PY' && ok || bad "the bolts on the flexible rings"
import json, sys
def walk(o, out):
    if isinstance(o, dict):
        if isinstance(o.get("id"), str) and "basis" in o: out.append(o)
        for v in o.values(): walk(v, out)
    elif isinstance(o, list):
        for v in o: walk(v, out)
    return out
def notes(o, out):
    if isinstance(o, dict):
        for k, v in o.items():
            if k == "notes" and isinstance(v, list): out += [str(n) for n in v]
            else: notes(v, out)
    elif isinstance(o, list):
        for v in o: notes(v, out)
    return out
flex, rigid = (json.load(open(p)) for p in sys.argv[1:3])
def one(d, i): return [c for c in walk(d, []) if c["id"] == i][0]
bf, br = one(flex, "bolt_force"), one(rigid, "bolt_force")
assert "rigid ring: 4 M / (n Db) - Fa / n" in br["basis"], br["basis"]
fa, m = br["governing_loads"]["Fa"]["value"], br["governing_loads"]["M"]["value"]
assert abs(br["value"]["value"] - (4 * m / (40 * 1.33) - fa / 40)) < 1e-9 * br["value"]["value"], br
assert "flexible ring" in bf["basis"], bf["basis"]
ratio = bf["value"]["value"] / br["value"]["value"]
assert ratio > 1.2, ratio
note = [n for n in notes(flex, []) if "bolts on the flexible ring" in n]
assert note and ("%.3g x" % ratio) in note[0], (note, ratio)
assert one(flex, "bolt_working_stress")["value"]["value"] > one(rigid, "bolt_working_stress")["value"]["value"]
assert one(flex, "bolt_clamp_load")["value"]["value"] < one(rigid, "bolt_clamp_load")["value"]["value"]
print("bolts on the webs structure: %.2f kN, %.3f x the rigid ring's %.2f kN" % (bf["value"]["value"] * 1e-3, ratio, br["value"]["value"] * 1e-3))
g = bf["governing_loads"]
print("%r,%r,%r" % (g["Fa"]["value"], g["Fr"]["value"], g["M"]["value"]), file=open(sys.argv[1] + ".load", "w"))
PY
# the run takes the largest over the structure's orientations: at least `distribution`'s at the
# same load (the structure at psi = 0, one of them)
"$SL" distribution -q "$T/webs-bolts.xml" --load "$(cat "$T/webs-bolts.json.load")" -o "$T/webs-bolts-dist.json" 2>"$T/err"
"$PY" - "$T/webs-bolts.json" "$T/webs-bolts-dist.json" <<'PY' && ok || bad "the run's bolt force is not the orientations' largest"
import json, sys
def walk(o, out):
    if isinstance(o, dict):
        if o.get("id") == "bolt_force": out.append(o)
        for v in o.values(): walk(v, out)
    elif isinstance(o, list):
        for v in o: walk(v, out)
    return out
run = walk(json.load(open(sys.argv[1])), [])[0]["value"]["value"]
at0 = json.load(open(sys.argv[2]))["flexible"]["bolts"][0]["force"]["value"]
assert run >= at0 * (1 - 1e-9) and run > 1.05 * at0, (run, at0)   # another orientation governs
print("bolts over 12 orientations %.2f kN, the structure at psi = 0 %.2f kN" % (run * 1e-3, at0 * 1e-3))
PY

# ---- the mounting face's lift-off (ring.h sl_ring_lift_off) -------------------------------------
# 12 M12 bolts: the joint opens.  A ring stiff against a uniform structure is a rigid flange: its
# bolt force is the rigid ring's (to 2e-3: the ring's k_2 against the structure's k) and the face
# lifts where fs (4 M cos(phi) / (n Db) - Fa / n) >= the opening force F_open the note gives, over
# 2 acos((F_open / fs + Fa / n) / (4 M / (n Db))) (by hand, to 1 deg); the webs structure's face
# lifts too, and the note says where.
bolts12='<bolts count="12" circle-diameter="1330" stress-area="84.3" property-class="10.9" load-factor="0.3" permissible-force="250" force-unit="kN" unit="mm" area-unit="mm²"/>'
sed "s|</raceway>|</raceway>$bolts12|" "$T/rigid.xml" > "$T/rigid12.xml"
sed "s|</raceway>|</raceway>$bolts12|" "$T/webs.xml" > "$T/webs12.xml"
make_case "$T/flange.xml" "<structure stress-unit=\"MPa\"><ring side=\"inner\" i-bending=\"0.01\" torsion=\"0.01\" stiffness=\"200\"/><ring side=\"outer\" i-bending=\"0.01\" torsion=\"0.01\" stiffness=\"200\"/></structure>$bolts12"
sed -i "s|$bolts12</raceway>|</raceway>$bolts12|" "$T/flange.xml"
for c in rigid12 flange webs12; do
  "$SL" run "$T/$c.xml" -o "$T/$c.pdf" >"$T/out" 2>"$T/err"
  [ -s "$T/$c.json" ] && ok || { bad "the $c run wrote no results"; cat "$T/err" >&2; }
done
"$PY" - "$T/flange.json" "$T/rigid12.json" "$T/webs12.json" <<'PY' && ok || bad "the face's lift-off"
import json, math, re, sys
def walk(o, out):
    if isinstance(o, dict):
        if isinstance(o.get("id"), str) and "basis" in o: out.append(o)
        for v in o.values(): walk(v, out)
    elif isinstance(o, list):
        for v in o: walk(v, out)
    return out
def notes(o, out):
    if isinstance(o, dict):
        for k, v in o.items():
            if k == "notes" and isinstance(v, list): out += [str(n) for n in v]
            else: notes(v, out)
    elif isinstance(o, list):
        for v in o: notes(v, out)
    return out
flange, rigid, webs = (json.load(open(p)) for p in sys.argv[1:4])
def one(d, i): return [c for c in walk(d, []) if c["id"] == i][0]
bf, br = one(flange, "bolt_force"), one(rigid, "bolt_force")
assert "flexible ring" in bf["basis"] and "rigid ring" in br["basis"]
assert abs(bf["value"]["value"] / br["value"]["value"] - 1) < 2e-3, (bf["value"], br["value"])
assert not [n for n in notes(rigid, []) if "lifts off" in n]
lift = [n for n in notes(flange, []) if "face lifts off" in n]
assert lift, notes(flange, [])
arc, fs, fopen = (float(x) for x in re.search(r"over (\S+) deg .* load x (\S+): .*Phi\) (\S+) kN", lift[0]).groups())
# the opening force against VDI 2230 R5's own figures: F_KR = FM,min - (1 - Phi) FA,max - FZ at the
# check's FA,max (R8's basis), so F_KR = 0 at F_open = F_KR / (1 - Phi) + FA,max, Phi = 0.3 as given
clamp = one(flange, "bolt_clamp_load")
fa_max = float(re.search(r"FA,max (\S+) kN", one(flange, "bolt_working_stress")["basis"]).group(1)) * 1e3
hand_open = clamp["value"]["value"] / 0.7 + fa_max
assert abs(fopen * 1e3 - hand_open) < 2e-3 * hand_open + 100, (fopen, hand_open)
fa, m = br["governing_loads"]["Fa"]["value"], br["governing_loads"]["M"]["value"]
hand = 2 * math.degrees(math.acos((fopen * 1e3 / fs + fa / 12) / (4 * m / (12 * 1.33))))
assert abs(arc - hand) <= 1.0, (arc, hand, lift[0])
def flex(o):
    if isinstance(o, dict):
        if isinstance(o.get("flexible"), dict): return o["flexible"]
        for v in o.values():
            r = flex(v)
            if r: return r
    elif isinstance(o, list):
        for v in o:
            r = flex(v)
            if r: return r
fj = flex(flange)["bolts"][0]   # the JSON says the same (results.schema.json raceway.flexible)
assert fj["ring"] == "outer" and abs(fj["force"]["value"] - bf["value"]["value"]) < 1e-6 * bf["value"]["value"]
assert abs(math.degrees(fj["lift_off"]["arc"]["value"]) - hand) <= 1.0 and abs(fj["lift_off"]["centre"]["value"] - math.pi) < 0.01
assert abs(fj["lift_off"]["opening_force"]["value"] - fopen * 1e3) < 0.01 * fopen * 1e3
assert flex(rigid) is None
w = [n for n in notes(webs, []) if "face lifts off" in n]
assert w, notes(webs, [])
print("lift-off: rigid flange %.0f deg (hand %.1f); webs: %s" % (arc, hand, w[0][20:]))
PY

# the open face in compression only (ring.h sl_ring_bolt_forces_open; by hand against the classic
# bolted flange's neutral axis in test_ring.c): bolts given rigid carry the open arc as the closed
# joint did, so the iterated force is the linear one (to 1e-9); with the bolts' stiffness (3e9 N/m
# each) the open arc softens to Phi times it and the bolt forces redistribute (by more than 0.5 %),
# the JSON's lift_off.force against its force_linear and a note say so.
sed 's|<ring side="outer" i-bending="0.01" torsion="0.01" stiffness="200"/>|<ring side="outer" i-bending="0.01" torsion="0.01" stiffness="200" bolt-stiffness="3e9" bolts="12"/>|' "$T/flange.xml" > "$T/flange-kb.xml"
grep -q 'bolt-stiffness="3e9"' "$T/flange-kb.xml" && ok || bad "flange-kb.xml: the bolts' stiffness not set"
"$SL" run "$T/flange-kb.xml" -o "$T/flange-kb.pdf" >"$T/out" 2>"$T/err"
[ -s "$T/flange-kb.json" ] && ok || { bad "the flange-kb run wrote no results"; cat "$T/err" >&2; }
"$PY" - "$T/flange.json" "$T/flange-kb.json" <<'PY' && ok || bad "the open face in compression only"
import json, sys
def flex(o):
    if isinstance(o, dict):
        if isinstance(o.get("flexible"), dict): return o["flexible"]
        for v in o.values():
            r = flex(v)
            if r: return r
    elif isinstance(o, list):
        for v in o:
            r = flex(v)
            if r: return r
def notes(o, out):
    if isinstance(o, dict):
        for k, v in o.items():
            if k == "notes" and isinstance(v, list): out += [str(n) for n in v]
            else: notes(v, out)
    elif isinstance(o, list):
        for v in o: notes(v, out)
    return out
rigid_b, soft_b = (json.load(open(p)) for p in sys.argv[1:3])
a = flex(rigid_b)["bolts"][0]["lift_off"]
assert a["iterated"] is True and a["arc"]["value"] > 0, a
assert abs(a["force"]["value"] - a["force_linear"]["value"]) < 1e-9 * a["force_linear"]["value"], a
b = flex(soft_b)["bolts"][0]["lift_off"]
assert b["iterated"] is True and b["arc"]["value"] > 0, b
assert abs(b["force"]["value"] / b["force_linear"]["value"] - 1) > 0.005, b
n = [x for x in notes(soft_b, []) if "compression only" in x]
assert n and ("%.4g kN" % (b["force"]["value"] * 1e-3)) in n[0], (n, b)
print("open face: bolts rigid %.2f kN (linear %.2f); bolts 3e9 N/m %.2f kN against the linear %.2f kN, arc %.0f deg" % (
    a["force"]["value"] * 1e-3, a["force_linear"]["value"] * 1e-3, b["force"]["value"] * 1e-3,
    b["force_linear"]["value"] * 1e-3, b["arc"]["value"] * 57.29578))
PY

# `distribution --flexible`'s bolts: the rigid flange at one load, 4 M / (n Db) - Fa / n by hand (to
# 2e-3, as the run's), its most loaded bolt at psi = 180 deg (opposite the pressed side)
"$SL" distribution "$T/flange.xml" --load 200e3,10e3,400e3 -o "$T/flange-dist.json" >"$T/out" 2>&1; got=$?
[ "$got" -le 1 ] && ok || { bad "distribution of the flange: exit $got"; cat "$T/out" >&2; }
"$PY" - "$T/flange-dist.json" <<'PY' && ok || bad "distribution's flexible bolts"
import json, math, sys
b = json.load(open(sys.argv[1]))["flexible"]["bolts"]
hand = 4 * 400e3 / (12 * 1.33) - 200e3 / 12
assert len(b) == 1 and b[0]["ring"] == "outer", b
assert abs(b[0]["force_rigid"]["value"] - hand) < 1e-9 * hand, b
assert abs(b[0]["force"]["value"] / hand - 1) < 2e-3, (b, hand)
assert abs(b[0]["psi"]["value"] - math.pi) < 0.01, b
PY
"$PY" tests/validate_results.py --strict-selftest standards/distribution.schema.json "$T/flange-dist.json" >"$T/val" 2>&1 \
  && ok || { bad "the flange's distribution JSON against the schema"; cat "$T/val" >&2; }

check_report test_flexible
