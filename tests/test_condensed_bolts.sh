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
# from the block's larger forces).
# usage: test_condensed_bolts.sh path/to/slewlife   (run from the source folder)
set -u
SL=$1
. "$(dirname "$0")/check.sh"
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
# matrix BOLTS FILE: the ring's stiffness with a block of BOLTS bolts (0: none)
matrix() {
  "$PY" - "$1" "$2" <<'PY'
import math, sys
nb, path = int(sys.argv[1]), sys.argv[2]
n = 96
th = [360.0 * j / n for j in range(n)]
k = [1e5 * (1 + 0.6 * math.cos(math.radians(12 * t))) for t in th]
rows = []
for i in range(n):
    r = [0.0] * n
    r[i] = k[i] + 2 * 2e5
    r[(i + 1) % n] -= 2e5
    r[(i - 1) % n] -= 2e5
    rows.append(r)
out = ["nodes %d" % n, " ".join("%.6f" % t for t in th)] + [" ".join("%.9g" % v for v in r) for r in rows]
if nb:
    step = 360.0 / nb
    ang = [step / 2 + step * b for b in range(nb)]
    infl = [[0.0] * n for _ in range(nb)]
    for j, t in enumerate(th):
        x = (t - step / 2) / step  # position between bolts
        lo = math.floor(x)
        u = x - lo
        infl[lo % nb][j] += 1 - u
        infl[(lo + 1) % nb][j] += u
    out += ["bolts %d" % nb, " ".join("%.6f" % a for a in ang)] + [" ".join("%.9g" % v for v in r) for r in infl]
open(path, "w").write("\n".join(out) + "\n")
PY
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
check_report test_condensed_bolts
