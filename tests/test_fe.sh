#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_fe.sh — the CalculiX route of the flexible rings (ring.h level 2): tests/fe/ring_on_plate.py
# meshes a ring on a plate held on four webs (gmsh), takes the compliance of its 96 raceway nodes
# from CalculiX's *GREEN and writes slewlife's text format; `slewlife distribution` reads it back
# for a 96-ball bearing under Fa alone and under Fa and M.  References: the model's own symmetry
# (four webs: the ball loads repeat every 90 deg and mirror about 0 deg under Fa alone; the most
# loaded ball over a web, the least between two), and an independent CalculiX static analysis
# (*STATIC with the balls' axial forces slewlife reports as *CLOAD at the raceway nodes): its
# nodal deflections must equal slewlife's ring deflections (within 1e-4 of the largest; the
# matrix's and the .dat's printed digits), which closes the loop file -> matrix -> interpolation ->
# equilibrium -> units.  Skipped (77) without gmsh or ccx (Debian's gmsh, calculix-ccx).
# usage: test_fe.sh path/to/slewlife   (run from the source folder)
set -u
SL=$1
command -v gmsh >/dev/null 2>&1 && command -v ccx >/dev/null 2>&1 || { echo "test_fe: gmsh or ccx missing: skipped"; exit 77; }
. "$(dirname "$0")/check.sh"
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
"$PY" tests/fe/ring_on_plate.py "$T/fe" >"$T/fe.log" 2>&1 && ok || { bad "ring_on_plate.py failed"; cat "$T/fe.log" >&2; }
cp "$T/fe/ring.txt" "$T/ring.txt"
race='<bearing name="RACE" type="four-point-ball" pitch-diameter="1250" unit="mm">\
    <geometry element-diameter="35" elements-per-row="96" rows="1" contact-angle="45" unit="mm" angle-unit="deg"/>\
    <raceway conformity-inner="0.53" conformity-outer="0.53" unit="mm">\
      <structure><ring side="inner" condensed="ring.txt" matrix-unit="mm/N"/></structure>\
    </raceway>\
  </bearing>'
sed "s|  <candidates catalogue=\"../standards/catalogue-sample.xml\"/>|  $race|" cases/excavator-working-cycle.xml > "$T/fe.xml"
"$SL" distribution "$T/fe.xml" --load 600e3,0,0 -o "$T/axial.json" 2>"$T/err" && ok || { bad "distribution, Fa"; cat "$T/err" >&2; }
"$PY" - "$T/axial.json" <<'PY' && ok || bad "Fa on four webs: the loads' symmetry and their maxima over the webs"
import json, sys
f = json.load(open(sys.argv[1]))["flexible"]
q = [e["q1"]["value"] for e in f["elements"]]
top = max(q)
assert all(abs(q[j] - q[(j + 24) % 96]) < 1e-6 * top for j in range(96))   # every 90 deg
assert all(abs(q[j] - q[(96 - j) % 96]) < 1e-6 * top for j in range(96))   # mirror about 0 deg
assert q.index(top) % 24 == 0 and q.index(min(q)) % 24 == 12, (q.index(top), q.index(min(q)))
assert f["ratio"]["value"] > 1.2, f["ratio"]
PY
"$SL" distribution "$T/fe.xml" --load 600e3,0,0.6e6 -o "$T/moment.json" 2>"$T/err" && ok || { bad "distribution, Fa and M"; cat "$T/err" >&2; }
# the independent static analysis: the mesh and webs of green.inp, the balls' forces as *CLOAD
"$PY" - "$T/moment.json" "$T/fe" <<'PY' && ok || bad "CalculiX's static deflections against slewlife's ring deflections"
import json, math, os, subprocess, sys
f = json.load(open(sys.argv[1]))["flexible"]; out = sys.argv[2]
deck = open(os.path.join(out, "green.inp")).read()
head = deck.split("*STEP")[0]
race = [int(l.split(",")[0]) for l in deck.split("*NSET, NSET=RACE\n")[1].split("*")[0].split("\n") if l.strip()]
nodes = {}
on = False
for line in open(os.path.join(out, "mesh.inp")):
    if line.startswith("*"):
        on = line.upper().startswith("*NODE"); continue
    if on and line.strip():
        v = [float(x) for x in line.split(",")]; nodes[int(v[0])] = v[1:3]
by_index = {}  # ball index j at psi = 2 pi j / 96 (first-ball-angle 0) -> node
for n in race:
    a = math.degrees(math.atan2(nodes[n][1], nodes[n][0])) % 360.0
    by_index[int(round(a / 3.75)) % 96] = n
force = [e["axial_force"]["value"] for e in f["elements"]]   # N, opening pair 1
w = [e["deflection"]["value"] for e in f["elements"]]       # m, closing pair 1: w = -C f
with open(os.path.join(out, "static.inp"), "w") as d:
    d.write(head + "*STEP\n*STATIC\n*CLOAD\n")
    d.write("".join("%d, 3, %.9e\n" % (by_index[j], -force[j]) for j in range(96)))
    d.write("*NODE PRINT, NSET=RACE\nU\n*END STEP\n")
subprocess.run(["ccx", "static"], cwd=out, check=True, stdout=subprocess.DEVNULL)
uz = {}
for line in open(os.path.join(out, "static.dat")):
    v = line.split()
    if len(v) == 4 and v[0].isdigit():
        uz[int(v[0])] = float(v[3]) * 1e-3   # mm to m
big = max(abs(x) for x in w)
err = max(abs(uz[by_index[j]] - w[j]) for j in range(96))
assert big > 1e-6 and err < 1e-4 * big, (err, big)
PY
# a matrix without a bolt block (this one: the ring one body with its plate, its bolts inside the
# matrix): a bolt circle on that ring keeps the rigid ring's force and the JSON says so (reference:
# 4 M / (n Db) - Fa / n by hand)
bolts='<bolts count="24" circle-diameter="1170" ring="inner" stress-area="353" property-class="10.9" load-factor="0.3" unit="mm" area-unit="mm²"/>'
sed "s|    </raceway>|    </raceway>$bolts|" "$T/fe.xml" > "$T/fe-bolts.xml"
"$SL" distribution "$T/fe-bolts.xml" --load 600e3,0,0.6e6 -o "$T/bolts.json" 2>"$T/err"; [ $? -le 1 ] && ok ||
  { bad "distribution with bolts, Fa and M"; cat "$T/err" >&2; }
"$PY" - "$T/bolts.json" <<'PY' && ok || bad "a matrix without a bolt block: the bolts from the rigid formula, said so"
import json, sys
b = json.load(open(sys.argv[1]))["flexible"]["bolts"]
rigid = 4 * 0.6e6 / (24 * 1.17) - 600e3 / 24
assert len(b) == 1 and b[0]["ring"] == "inner" and "no bolt block" in b[0]["source"], b
assert b[0]["force"]["value"] == b[0]["force_rigid"]["value"] and abs(b[0]["force"]["value"] - rigid) < 1e-9 * rigid, b
assert b[0]["psi"] is None, b
PY
# the run keeps the rigid ring's bolt force on a condensed ring and its notes say so
"$SL" run "$T/fe-bolts.xml" -o "$T/fe-bolts.pdf" >/dev/null 2>"$T/err"; [ $? -le 1 ] && ok || { bad "run with bolts"; cat "$T/err" >&2; }
grep -q "the inner ring's bolts from the rigid ring's 4 M / (n Db) - Fa / n: its condensed matrix has no bolt block" \
  "$T/fe-bolts.json" && ok || bad "the run's note on a condensed ring's bolts"
check_report test_fe
