#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_condensed_bolts.sh — `slewlife run`'s bolts on a condensed ring (ring.h level 2) with a bolt
# block (issue 27): the bolt checks and the bolt fatigue take the block's forces, linear in the
# balls' forces (ring.h sl_ring_condensed_bolt_forces), at the governing loads.  The matrix is made
# here (no CalculiX): 96 raceway nodes of a 1250 mm ring, each on its own support k (1 + 0.6 cos 12
# theta) 1e5 N/mm coupled to its neighbours by 2e5 N/mm (a stiffness: symmetric, diagonally
# dominant), 24 bolts at 7.5 + 15 i deg, a node's unit load shared by its two neighbouring bolts in
# proportion to its nearness (statics of a ring resting on them: each column sums to 1).  The
# structure repeats every 30 deg, the run's 12 orientations of it (raceway_pass.h) map it onto
# itself, so the run's most loaded bolt must equal `distribution --flexible`'s at angle 0.
# References: `slewlife distribution` at the run's governing loads (the bolt_force check's, and a
# load case's times its fstat), within 1e-9; the same matrix without its block, and with a block of
# 12 bolts for the circle's 24: the rigid ring's 4 M / (n Db) - Fa / n by hand (1e-9), and the notes
# say why; the bolt fatigue damage rises above the rigid ring's (the EN 1993-1-9 check, the stress ranges
# from the block's larger forces); the face's lift-off at the block's bolts against a rigid flange by
# hand (below).
# usage: test_condensed_bolts.sh path/to/slewlife   (run from the source folder)
set -u
SL=$1
. "$(dirname "$0")/check.sh"
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
# matrix BOLTS FILE: the ring's stiffness with a block of BOLTS bolts (0: none)
matrix() {
  "$PY" tests/condensed_matrix.py "$1" "$2"
}
matrix 24 "$T/block.txt" && matrix 0 "$T/none.txt" && matrix 12 "$T/twelve.txt" && ok || bad "the matrices were not made"
# case NAME MATRIX: the working cycle's bearing replaced by the condensed ring's, a load case added
case_of() {
  race="<bearing name=\"RACE\" type=\"four-point-ball\" pitch-diameter=\"1250\" unit=\"mm\">\\
    <geometry element-diameter=\"35\" elements-per-row=\"96\" rows=\"1\" contact-angle=\"45\" unit=\"mm\" angle-unit=\"deg\"/>\\
    <raceway conformity-inner=\"0.53\" conformity-outer=\"0.53\" unit=\"mm\">\\
      <structure><ring side=\"outer\" condensed=\"$2\" matrix-unit=\"N/mm\"/></structure>\\
    </raceway>\\
    <bolts count=\"24\" circle-diameter=\"1290\" ring=\"outer\" stress-area=\"353\" permissible-force=\"400\" load-factor=\"0.3\" unit=\"mm\" area-unit=\"mm²\" force-unit=\"kN\"/>\\
  </bearing>"
  lc='  <load-case name="overload" purpose="test" fstat="1.25"><loads fa="300" fr="0" m="900" moment-angle="0" force-unit="kN" moment-unit="kN·m"/></load-case>'
  sed -e "s|  <candidates catalogue=\"../standards/catalogue-sample.xml\"/>|  $race|" -e "s|^  </cycle>|  </cycle>\\
$lc|" cases/excavator-working-cycle.xml > "$T/$1.xml"
  grep -q 'name="overload"' "$T/$1.xml" && grep -q 'name="RACE"' "$T/$1.xml" && ok || bad "$1.xml not made"
}
case_of block block.txt
case_of none none.txt
case_of twelve twelve.txt
# ---- bad input first: a block whose column does not sum to 1 is refused by the run
sed '$ s/^[^ ]* /0.9 /' "$T/block.txt" > "$T/broken.txt"
case_of broken broken.txt
"$SL" run -q "$T/broken.xml" -o "$T/broken.pdf" >"$T/out" 2>"$T/err"; st=$?
[ "$st" -ge 2 ] && ok || bad "a broken bolt block: exit $st, expected >= 2"
expect_message "a broken bolt block" "sum to"
for c in block none twelve; do
  "$SL" run -q "$T/$c.xml" -o "$T/$c.pdf" >"$T/out" 2>"$T/err"
  [ -s "$T/$c.json" ] && ok || { bad "$c: no results"; cat "$T/err" >&2; }
done
# the governing loads of the run's bolt checks (the cycle's and the load case's)
"$PY" - "$T/block.json" > "$T/loads" <<'PY' || bad "the governing loads"
import json, sys
c = json.load(open(sys.argv[1]))["candidates"][0]
for cid in ("bolt_force", "loadcase_bolt_force"):
    g = next(ch for ch in c["checks"] if ch["id"] == cid)["governing_loads"]
    print("%.17g,%.17g,%.17g" % (g["Fa"]["value"], g["Fr"]["value"], abs(g["M"]["value"])))
PY
i=0
while read -r load; do
  i=$((i + 1))
  "$SL" distribution "$T/block.xml" --load "$load" -o "$T/d$i.json" >"$T/out" 2>"$T/err"; [ $? -le 1 ] && ok ||
    { bad "distribution at $load"; cat "$T/err" >&2; }
done < "$T/loads"
"$PY" - "$T" <<'PY' && ok || bad "the run's bolts against distribution --flexible's, and the rigid formula without the block"
import json, sys
T = sys.argv[1]
def cand(name):
    return json.load(open("%s/%s.json" % (T, name)))["candidates"][0]
def check(c, cid):
    return next(ch for ch in c["checks"] if ch["id"] == cid)
def dist(i):
    b = json.load(open("%s/d%d.json" % (T, i)))["flexible"]["bolts"]
    assert len(b) == 1 and "bolt block (24 bolts)" in b[0]["source"], b
    return b[0]["force"]["value"], b[0]["force_rigid"]["value"]
def rigid(g):  # 4 M / (n Db) - Fa / n by hand
    return 4 * abs(g["M"]["value"]) / (24 * 1.29) - g["Fa"]["value"] / 24
blk = cand("block")
bf, lb = check(blk, "bolt_force"), check(blk, "loadcase_bolt_force")
(f1, r1), (f2, r2) = dist(1), dist(2)
print("block: bolt_force %.6g N (distribution %.6g, rigid %.6g); load case %.6g N (fstat x distribution %.6g, rigid %.6g)"
      % (bf["value"]["value"], f1, r1, lb["value"]["value"], 1.25 * f2, 1.25 * r2))
assert abs(bf["value"]["value"] - f1) < 1e-9 * f1, (bf["value"], f1)
assert lb["governing_loads"]["factor"]["value"] == 1.25
assert abs(lb["value"]["value"] - 1.25 * f2) < 1e-9 * f2, (lb["value"], f2)
assert abs(f1 / r1 - 1) > 0.05 and abs(f2 / r2 - 1) > 0.05, (f1, r1, f2, r2)  # the block is not the rigid formula
assert "flexible ring" in bf["basis"] and "flexible rings on this structure" in check(blk, "bolt_fatigue_damage")["basis"]
assert any("from its condensed matrix's bolt block" in n for n in blk["notes"]), blk["notes"]
# the fatigue from the block too: its stress ranges (the block's forces 1.37 x the rigid ring's here) raise the damage
dmg = lambda c: check(c, "bolt_fatigue_damage")["value"]["value"]
assert dmg(blk) > 1.1 * dmg(cand("none")) > 0.0, (dmg(blk), dmg(cand("none")))
for name, why in (("none", "its condensed matrix has no bolt block"), ("twelve", "bolt block has 12 bolts, the circle 24")):
    c = cand(name)
    b, l = check(c, "bolt_force"), check(c, "loadcase_bolt_force")
    assert abs(b["value"]["value"] - rigid(b["governing_loads"])) < 1e-9 * b["value"]["value"], (name, b)
    assert abs(l["value"]["value"] - 1.25 * rigid(l["governing_loads"])) < 1e-9 * l["value"]["value"], (name, l)
    assert "rigid ring" in b["basis"] and "flexible" not in check(c, "bolt_fatigue_damage")["basis"], name
    assert any(why in n for n in c["notes"]), (name, c["notes"])
PY
# ---- the face's lift-off at the block's bolts (ring.h sl_ring_condensed_lift_off) ----------------
# A rigid flange as the block: 24 bolts at 15 b deg on Db = 1290 mm; a ball force P at node j on the
# pitch circle Dpw = 1250 mm, pressing the outer ring up into the upper carriage it is bolted to, is
# the bolts' Fa = P and a moment P Dpw / 2 in compression, so bolt b's tension is -(1/n + 2 Dpw
# cos(theta_b - theta_j) / (n Db)) P (columns summing to -1, the rigid flange's statics) and
# the bolts' forces 4 M cos(theta_b - pi) / (n Db) - Fa / n, the rigid ring's (the balls' axial forces
# carry M to 3e-4 here: their centres move radially under load).  VDI 2230 by hand: M20 x 2.5 10.9,
# muG 0.12, nu 0.9, Rp0.2 940 MPa and As 245 mm^2 (ISO 898-1), d2 = d - 0.649519 P (ISO 724), d0 the
# diameter of As, FM,zul = nu Rp0.2 As / sqrt(1 + 3 (1.5 d2/d0 (P/(pi d2) + 1.155 muG))^2) (R7:
# 186.0 kN, Table A1 186 kN), FM,min = FM,zul / 1.6, FZ 10 kN, Phi 0.3: f_open = (FM,min - FZ) / (1 -
# Phi) (R5's F_KR = 0).  The load case (fstat 1.25, Fa 300 kN, M 1600 kN m) governs: the bolts within
# +-acos((f_open / 1.25 + Fa / n) / (4 M / (n Db))) of 180 deg lift, 7 of them (+-49.6 deg: +-45
# lifts, +-60 not), 105 deg in one run, the most loaded at 180 deg; a note says the open face's
# redistribution is not verified (the block is linear).  At M 600 kN m the face stays closed.
"$PY" - "$T/flange.txt" <<'PY' && ok || bad "the flange block not made"
import math, sys
n, nb, dpw, db = 96, 24, 1.25, 1.29
th = [360.0 * j / n for j in range(n)]
rows = []
for i in range(n):
    r = [0.0] * n
    r[i] = 1e5 + 2 * 2e5
    r[(i + 1) % n] -= 2e5
    r[(i - 1) % n] -= 2e5
    rows.append(r)
out = ["nodes %d" % n, " ".join("%.6f" % t for t in th)] + [" ".join("%.9g" % v for v in r) for r in rows]
ang = [360.0 * b / nb for b in range(nb)]
infl = [[-(1.0 / nb + 2 * dpw * math.cos(math.radians(a - t)) / (nb * db)) for t in th] for a in ang]
out += ["bolts %d" % nb, " ".join("%.6f" % a for a in ang)] + [" ".join("%.17g" % v for v in r) for r in infl]
open(sys.argv[1], "w").write("\n".join(out) + "\n")
PY
vdi='<bolts count="24" circle-diameter="1290" ring="outer" stress-area="245" load-factor="0.3" unit="mm" area-unit="mm²"><vdi2230 property-class="10.9" thread="20" pitch="2.5" head-diameter="30" hole-diameter="22" thread-friction="0.12" head-friction="0.12" tightening-factor="1.6" embedding-loss="10" unit="mm" force-unit="kN"/></bolts>'
case_of flange flange.txt
for m in 1600 600; do
  sed -e "s|<bolts count=\"24\"[^>]*/>|$vdi|" -e "s|fa=\"300\" fr=\"0\" m=\"900\"|fa=\"300\" fr=\"0\" m=\"$m\"|" "$T/flange.xml" > "$T/flange$m.xml"
  grep -q "m=\"$m\"" "$T/flange$m.xml" && grep -q "<vdi2230" "$T/flange$m.xml" && ok || bad "flange$m.xml not made"
  "$SL" run -q "$T/flange$m.xml" -o "$T/flange$m.pdf" >"$T/out" 2>"$T/err"
  [ -s "$T/flange$m.json" ] && ok || { bad "flange$m: no results"; cat "$T/err" >&2; }
done
"$PY" - "$T" <<'PY' && ok || bad "the face's lift-off at the block's bolts"
import json, math, re, sys
T = sys.argv[1]
n, db, fs, fa = 24, 1.29, 1.25, 300e3
d, p, mu = 20e-3, 2.5e-3, 0.12
a_s, d2 = 245e-6, d - 0.649519 * p
d0 = math.sqrt(4 * a_s / math.pi)
fm_zul = 0.9 * 940e6 * a_s / math.sqrt(1 + 3 * (1.5 * d2 / d0 * (p / (math.pi * d2) + 1.155 * mu)) ** 2)
f_open = (fm_zul / 1.6 - 10e3) / 0.7
for m, lifted in ((1600e3, 7), (600e3, 0)):
    c = json.load(open("%s/flange%d.json" % (T, m / 1e3)))["candidates"][0]
    lo = c["raceway"]["flexible"]["bolts"][0]["lift_off"]
    hand = [b for b in range(n) if fs * (4 * m * math.cos(math.radians(15 * b) - math.pi) / (n * db) - fa / n) >= f_open]
    top = fs * (4 * m / (n * db) - fa / n)
    print("M %.0f kN m: opening %.1f kN (hand %.1f), top bolt %.2f kN (hand %.2f), arc %.1f deg (hand %d bolts x 15)" % (
        m * 1e-3, lo["opening_force"]["value"] * 1e-3, f_open * 1e-3, lo["force"]["value"] * 1e-3, top * 1e-3,
        math.degrees(lo["arc"]["value"]), len(hand)))
    assert len(hand) == lifted, hand
    assert abs(lo["opening_force"]["value"] / f_open - 1) < 1e-3, (lo, f_open)
    assert abs(lo["force"]["value"] / top - 1) < 1e-3 and lo["force"] == lo["force_linear"], (lo, top)
    assert abs(lo["arc"]["value"] - math.radians(15 * lifted)) < 1e-9, lo
    assert abs(lo["longest"]["value"] - lo["arc"]["value"]) < 1e-9, lo
    assert lo["iterated"] is False and lo["redistribution_verified"] is (lifted == 0), lo
    notes = [x for x in c["notes"] if "ring's face" in x or "open face" in x]
    if lifted:
        assert abs(lo["centre"]["value"] - math.pi) < 1e-9, lo
        assert any("face lifts off over 105 deg" in x for x in notes), notes
        assert any("redistribution after opening not verified" in x for x in notes), notes
    else:
        assert any("face stays closed all round" in x for x in notes) and not any("not verified" in x for x in notes), notes
PY
"$PY" tests/validate_results.py --strict-selftest standards/results.schema.json "$T/flange1600.json" "$T/flange600.json" \
  >"$T/val" 2>&1 && ok || { bad "the lift-off's results against results.schema.json"; cat "$T/val" >&2; }
check_report test_condensed_bolts
