#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_boltfat.sh — the bolts' fatigue on the flexible rings (issue 27; raceway_pass.h
# sl_flexible_fatigue_t): with a <structure> each sample's most loaded bolt comes from the flexible
# rings.  Cases: cases/excavator-soft-sector.xml without VDI 2230 data (so that EN 1993-1-9's
# category 50 check bolt_fatigue_damage is reported) and with load-factor 1 (so that the rigid
# ring's stress ranges reach the S-N line: a damage of 0 on both sides could not fail).
#   bad input first: a structure whose inner ring is wider than the schema allows is refused, and one
#     softer than its 0.01 N/mm per mm;
#   the rigid limit: the same case with no <structure> (today's rigid 4 M / (n Db) - Fa / n) against
#     rings of 1000 x 1000 mm and 500 x 500 mm on uniform structures: the bolt force and the bolt
#     fatigue damage approach the rigid ones as the thin ring's k / (k + k_2) falls (Hetenyi, Beams on
#     Elastic Foundation, 1946: a ring's n-th harmonic passes the foundation by k / (k + k_n), k_n
#     ring.h's closed form with Timoshenko's shear in series): |F / F_rigid - 1| <= k / (k + k_2) and
#     |D / D_rigid - 1| <= (1 + k / (k + k_2))^5 - 1 (category 50's S-N slope m <= 5), and the
#     deviations order as the ratios do; the limit itself to 1e-9: 1000 mm rings on 0.01 and 0.1 N/mm
#     per mm (the schema's softest, ring.h's solve in x + w) deviate by k / (k + k_2) times a factor
#     (the balls' harmonics n >= 2 over the statics), linear in k: the two runs' deviations stand as
#     their stiffnesses (10 to 1e-3), each below 1e-8 of force and 3e-8 of damage, and their
#     extrapolation to k = 0 (Richardson, first order) is the rigid force and damage to 1e-9;
#   the other limit, a rigid structure (1e11 and 1e12 N/mm per mm, the schema's stiffest): the raceway's
#     flexible Qmax deviates from the rigid rings' as the structure's compliance, 1 / k (the two runs' by
#     10 to 3 %), below 1e-8 at 1e12, extrapolated to 1 / k = 0 the rigid Qmax to 1e-9; the bolts there
#     carry the balls' load zone through a ring that no longer spreads it (k_n << k), not the rigid
#     flange's cosine: above 4 M / (n Db) - Fa / n;
#   the soft sector: the shipped structure (200 against 8000 N/mm per mm under the boom foot) raises
#     the most loaded bolt 2.6 x (the static check) and so its stress ranges: the damage rises above
#     the rigid ring's; the check's basis says "flexible rings on this structure" (the rigid case's
#     does not).
# usage: test_boltfat.sh path/to/slewlife   (run from the source folder)
set -u
SL=$1
. "$(dirname "$0")/check.sh"
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
S=cases/excavator-soft-sector.xml
sed -e 's/ property-class="10.9"//' -e 's/load-factor="0.3"/load-factor="1"/' "$S" > "$T/soft.xml"
grep -q 'load-factor="1"' "$T/soft.xml" && ! grep -q 'property-class' "$T/soft.xml" && ok || bad "soft.xml not made"
# structure NAME WIDTH STIFFNESS: both rings WIDTH x WIDTH mm on a uniform STIFFNESS (N/mm per mm)
structure() {
  "$PY" - "$T/soft.xml" "$T/$1.xml" "$2" "$3" <<'PY'
import re, sys
s = open(sys.argv[1]).read()
w, k = sys.argv[3], sys.argv[4]
new = ('<structure unit="mm" stress-unit="MPa">'
       '<ring side="inner" frame="upper" width="%s" height="%s" stiffness="%s"/>'
       '<ring side="outer" frame="lower" width="%s" height="%s" stiffness="%s"/></structure>' % (w, w, k, w, w, k))
s2 = re.sub(r'<structure unit="mm".*?</structure>', new if w != "none" else "", s, flags=re.S)
assert s2 != s
open(sys.argv[2], "w").write(s2)
PY
}
# ---- bad input first
structure wide 2000 4000
"$SL" validate "$T/wide.xml" >"$T/out" 2>"$T/err"; st=$?
[ "$st" = 2 ] && ok || bad "a 2 m ring: exit $st, expected 2"
expect_message "a 2 m ring" "@width"
structure limp 1000 0.001
"$SL" validate "$T/limp.xml" >"$T/out" 2>"$T/err"; st=$?
[ "$st" = 2 ] && ok || bad "a structure of 0.001 N/mm per mm: exit $st, expected 2"
expect_message "0.001 N/mm per mm" "@stiffness"
# ---- the runs
structure rigid none 0
structure w1000k4000 1000 4000
structure w1000k1000 1000 1000
structure w500k4000 500 4000
structure w1000k001 1000 0.01
structure w1000k01 1000 0.1
structure w1000k1e11 1000 1e11
structure w1000k1e12 1000 1e12
for c in soft rigid w1000k4000 w1000k1000 w500k4000 w1000k001 w1000k01 w1000k1e11 w1000k1e12; do
  "$SL" run -q "$T/$c.xml" -o "$T/$c.pdf" >"$T/out" 2>"$T/err"
  [ -s "$T/$c.json" ] && ok || { bad "$c: no results"; cat "$T/err" >&2; }
done
"$PY" - "$T" <<'PY' && ok || bad "the rigid limit and the soft sector"
import json, math, sys
T = sys.argv[1]
def check(name, cid):
    c = json.load(open("%s/%s.json" % (T, name)))["candidates"][0]
    return next(ch for ch in c["checks"] if ch["id"] == cid)
def fd(name):
    return check(name, "bolt_force")["value"]["value"], check(name, "bolt_fatigue_damage")["value"]["value"]
fr, dr = fd("rigid")
assert dr > 0.01, "the rigid damage %g: the test needs the S-N line reached" % dr
# the thin ring's k_2 (ring.h): n^2 (n^2-1)^2 EI GJ / (R^4 (EI + n^2 GJ)), shear R^2/(n^2 kappa G A) in series
E, nu = 207e9, 0.3
G = E / (2 * (1 + nu))
R = 0.625  # Dpw / 2
def ratio(width_mm, k_nmm):
    b = h = width_mm * 1e-3
    area, i = b * h, h * b ** 3 / 12
    j = b * b ** 3 * (1 / 3 - 0.21 * (b / b) * (1 - b ** 4 / (12 * b ** 4)))  # Roark table 10.7 case 4
    n = 2
    kn = n ** 2 * (n ** 2 - 1) ** 2 * E * i * G * j / (R ** 4 * (E * i + n ** 2 * G * j))
    kn = 1 / (1 / kn + R ** 2 / (n ** 2 * 5 / 6 * G * area))
    k = k_nmm * 1e6
    return k / (k + kn)
dev = []
for name, w, k in (("w1000k1000", 1000, 1000), ("w1000k4000", 1000, 4000), ("w500k4000", 500, 4000)):
    f, d = fd(name)
    eps = ratio(w, k)
    ef, ed = f / fr - 1, d / dr - 1
    print("%-11s k/(k+k2) %.2e: force %+.2e, damage %+.2e (bounds %.2e, %.2e)" % (name, eps, ef, ed, eps, (1 + eps) ** 5 - 1))
    assert abs(ef) <= eps, (name, ef, eps)
    assert abs(ed) <= (1 + eps) ** 5 - 1, (name, ed, eps)
    dev.append((eps, abs(ef), abs(ed)))
assert dev[0][0] < dev[1][0] < dev[2][0]
assert dev[0][1] < dev[1][1] < dev[2][1] and dev[0][2] < dev[1][2] < dev[2][2], dev
# the rigid limit to 1e-9: deviations linear in k, extrapolated to k = 0
(f1, d1), (f2, d2) = fd("w1000k001"), fd("w1000k01")
k1, k2 = 0.01, 0.1
e1, e2 = f1 / fr - 1, f2 / fr - 1
g1, g2 = d1 / dr - 1, d2 / dr - 1
print("k 0.01, 0.1 N/mm per mm: force %+.3e, %+.3e (k/(k+k2) %.2e), damage %+.3e, %+.3e" % (e1, e2, ratio(1000, k1), g1, g2))
assert abs(e1) <= ratio(1000, k1) and abs(e2) <= ratio(1000, k2), (e1, e2)
assert abs(e1) < 1e-8 and abs(g1) < 3e-8 and e1 != 0.0 and g1 != 0.0, (e1, g1)
assert abs(e2 / e1 / 10 - 1) < 1e-3 and abs(g2 / g1 / 10 - 1) < 1e-3, (e2 / e1, g2 / g1)
f0 = f1 - (f2 - f1) * k1 / (k2 - k1)  # Richardson: F(k) = F0 + c k
d0 = d1 - (d2 - d1) * k1 / (k2 - k1)
print("extrapolated to k = 0: force %+.2e, damage %+.2e of the rigid" % (f0 / fr - 1, d0 / dr - 1))
assert abs(f0 / fr - 1) < 1e-9 and abs(d0 / dr - 1) < 1e-9, (f0 / fr - 1, d0 / dr - 1)
# the rigid structure: Qmax to the rigid rings' as 1 / k
def qmax(name):
    f = json.load(open("%s/%s.json" % (T, name)))["candidates"][0]["raceway"]["flexible"]
    return f["q_max"]["value"], f["q_max_rigid"]["value"]
(q1, qr1), (q2, qr2) = qmax("w1000k1e11"), qmax("w1000k1e12")
assert qr1 == qr2
u1, u2 = q1 / qr1 - 1, q2 / qr2 - 1
qinf = q2 + (q2 - q1) * (1 / 1e12) / (1 / 1e11 - 1 / 1e12)  # Richardson in 1 / k
print("k 1e11, 1e12 N/mm per mm: Qmax %+.3e, %+.3e of the rigid (ratio %.3f), extrapolated %+.2e" % (u1, u2, u1 / u2, qinf / qr2 - 1))
assert abs(u2) < 1e-8 and u2 != 0.0 and abs(u1 / u2 / 10 - 1) < 0.03, (u1, u2)
assert abs(qinf / qr2 - 1) < 1e-9, qinf / qr2 - 1
assert fd("w1000k1e12")[0] > 1.2 * fr
fs, ds = fd("soft")
print("soft sector: force %.4g kN (rigid %.4g), damage %.4g (rigid %.4g)" % (fs * 1e-3, fr * 1e-3, ds, dr))
assert fs > fr and ds > dr
assert "flexible rings on this structure" in check("soft", "bolt_fatigue_damage")["basis"]
assert "flexible rings" not in check("rigid", "bolt_fatigue_damage")["basis"]
PY
# ---- the candidate's flexible rings (raceway_pass.h sl_flexible_rings_t) are made once a process and
# shared by the bolts' fatigue grid and the static bolt check: the soft sector's cycle in 3 pieces, each
# its own process with its own grid, merged (the static check made from the states, its rings made
# there) gives the one run's checks, every value bit for bit (reference: the one run, whose grid and
# static check share one set of rings; merge.h: a merge is the one run's results)
for i in 1 2 3; do
  "$SL" run -q --piece=$i/3 --state="$T/p$i.state" "$T/soft.xml" >"$T/out" 2>"$T/err"
  [ -s "$T/p$i.state" ] && ok || { bad "piece $i: no state"; cat "$T/err" >&2; }
done
"$SL" merge -q "$T/p1.state" "$T/p2.state" "$T/p3.state" -o "$T/merged.pdf" >"$T/out" 2>"$T/err"
st=$? # 1: the verdict (the damage fails)
[ "$st" = 1 ] && [ -s "$T/merged.json" ] && ok || { bad "merge: exit $st, expected 1 (the damage fails)"; cat "$T/err" >&2; }
"$PY" - "$T/soft.json" "$T/merged.json" <<'PY' && ok || bad "the merged pieces against the one run"
import json, sys
one, merged = (json.load(open(f))["candidates"][0]["checks"] for f in sys.argv[1:3])
pairs = [(a["id"], a["value"], b["value"]) for a, b in zip(one, merged)]
assert len(one) == len(merged) and all(a["id"] == b["id"] for a, b in zip(one, merged))
assert any(i == "bolt_fatigue_damage" and a["value"] > 0.01 for i, a, b in pairs), "no bolt damage to compare"
bad = [(i, a, b) for i, a, b in pairs if a != b]
assert not bad, bad
PY
check_report test_boltfat
