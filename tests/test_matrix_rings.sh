#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_matrix_rings.sh — the composition matrix of the two flexible-ring structures that
# test_matrix.sh does not hold (issue 29's gaps), each on both cycles and in every mode:
#   the structure:  a condensed ring with a `bolts 24` block (test_condensed_bolts.sh's matrix,
#                   made here by the same Python: 96 nodes, 24 bolts) and the case's <bolts>;
#                   a ring given by its section on a radial bed (<ring radial-stiffness=...>,
#                   test_flexible.sh's rad1)
#   the cycle:      computed (the working cycle) or measured (its history, every fifth row)
#   the mode:       one run; the run split into 2 pieces (run --state --piece) and merged; a
#                   2-variant sweep of the structure's own parameter (the bolts' load factor,
#                   the radial stiffness), its first variant the case's value
# References, from outside each mode: the merge is the one run (its exit and its JSON, byte for
# byte, the file names aside: the checks exactly); the sweep's variant 0 is the case as it is,
# so its every check value and utilisation in BASE-sweep.csv is the one run's JSON figure,
# exactly (both the shortest round-trip text of the same double, numfmt.h), and variant 1 (the
# parameter changed) moves the figure the parameter acts on (the bolts' fatigue damage, the
# raceway pressure's safety), so the sweep does run the structure; the run on the condensed
# ring names its bolt block (test_condensed_bolts.sh ties its force to `distribution`), the
# radial bed changes the run's raceway figure against the same ring without it.
# The cycles are sampled at 0.05 s to keep it short (about 6 s of CPU in all).
# usage: test_matrix_rings.sh path/to/slewlife   (run from the source folder)
set -u
SL=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
. "$(dirname "$0")/check.sh"
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
export SOURCE_DATE_EPOCH=1700000000
W="$T/w"
mkdir -p "$W"

# ---- the cases --------------------------------------------------------------------------------
# the condensed ring's stiffness with its bolt block: test_condensed_bolts.sh's matrix 24
"$PY" tests/condensed_matrix.py 24 "$W/block.txt" && ok || bad "the condensed matrix was not made"
awk '/^#/ || /^[a-z]/ { print; next } { if (k++ % 5 == 0) print }' cases/excavator-measured.csv > "$W/excavator-measured.csv"
# case CYCLE STRUCTURE FILE: the cycle's case with its candidates replaced by the one bearing RACE
case_of() {
  src=cases/excavator-working-cycle.xml
  [ "$1" = measured ] && src=cases/excavator-measured.xml
  if [ "$2" = bolts ]; then
    ne=96
    st='<structure><ring side="outer" condensed="block.txt" matrix-unit="N/mm"/></structure>'
    bolts='<bolts count="24" circle-diameter="1290" ring="outer" stress-area="353" permissible-force="400" load-factor="0.3" unit="mm" area-unit="mm²" force-unit="kN"/>'
  else
    ne=97
    st="<structure unit=\"mm\" stress-unit=\"MPa\"><ring side=\"inner\" width=\"80\" height=\"70\" stiffness=\"1e5\"${4:-}/></structure>"
    bolts=''
  fi
  race="<bearing name=\"RACE\" type=\"four-point-ball\" pitch-diameter=\"1250\" unit=\"mm\">\\
    <geometry element-diameter=\"35\" elements-per-row=\"$ne\" rows=\"1\" contact-angle=\"45\" unit=\"mm\" angle-unit=\"deg\"/>\\
    <raceway conformity-inner=\"0.53\" conformity-outer=\"0.53\" unit=\"mm\">$st</raceway>$bolts\\
  </bearing>"
  sed -e 's/step="0.01"/step="0.05"/' -e "s|  <candidates catalogue=\"../standards/catalogue-sample.xml\"/>|  $race|" \
    "$src" > "$3"
  grep -q 'name="RACE"' "$3" && grep -q 'step="0.05"' "$3" && ok || bad "$3 not made (the shipped case changed?)"
}
for cy in computed measured; do
  case_of $cy bolts "$W/$cy-bolts.xml"
  case_of $cy radial "$W/$cy-radial.xml" ' radial-stiffness="500"'
done
case_of computed radial "$W/computed-flat.xml" '' # the same ring, radially rigid
grep -q 'radial-stiffness="500"' "$W/measured-radial.xml" && grep -q 'bolts 24' "$W/block.txt" && \
  ! grep -q 'radial-stiffness' "$W/computed-flat.xml" && ok || bad "a structure is not in its case"

# the sweep's parameter of each structure: its case value first
vary_of() {
  case $1 in
    bolts) echo '/dutycycle/bearing/bolts/@load-factor=0.3,0.45' ;;
    radial) echo '/dutycycle/bearing/raceway/structure/ring/@radial-stiffness=500,1000' ;;
  esac
}

# ---- the cells ----------------------------------------------------------------------------------
cd "$W" || exit 1
for cy in computed measured; do
  for s in bolts radial; do
    c=$cy-$s
    "$SL" run -q "$c.xml" -o "run-$c/r.pdf" >"$T/out" 2>"$T/err"; echo $? > "run-$c.rc"
    [ "$(cat "run-$c.rc")" -le 1 ] && [ -s "run-$c/r.json" ] && ok || { bad "$c: run exit $(cat "run-$c.rc")"; cat "$T/err" >&2; }
    rc=0
    for i in 1 2; do
      "$SL" run -q "$c.xml" --state="m-$c-$i.state" --piece=$i/2 >"$T/out" 2>"$T/err" || { rc=$?; break; }
    done
    [ $rc = 0 ] && { "$SL" merge -q "m-$c-2.state" "m-$c-1.state" -o "merge-$c/r.pdf" >"$T/out" 2>"$T/err"; rc=$?; }
    sed -e '/"input"/d' -e "s|run-$c/r|X|g" "run-$c/r.json" > "$T/ref.json"
    sed -e '/"input"/d' -e "s|merge-$c/r|X|g" "merge-$c/r.json" > "$T/got.json" 2>/dev/null
    { [ "$rc" = "$(cat "run-$c.rc")" ] && cmp -s "$T/ref.json" "$T/got.json"; } && ok ||
      { bad "$c: merge of 2 pieces exit $rc (the run's $(cat "run-$c.rc")) or its JSON differs from the one run"; head -c 300 "$T/err" >&2; }
    "$SL" sweep -q -j 1 "$c.xml" --vary "$(vary_of $s)" -o "sweep-$c/s" >"$T/out" 2>"$T/err"; rc=$?
    [ $rc -le 1 ] && [ "$(wc -l < "sweep-$c/s-sweep.csv" 2>/dev/null)" = 3 ] && ok ||
      { bad "$c: sweep exit $rc"; cat "$T/err" >&2; }
  done
done
"$SL" run -q computed-flat.xml -o run-flat/r.pdf >"$T/out" 2>"$T/err"
[ -s run-flat/r.json ] && ok || { bad "the radially rigid ring: no run"; cat "$T/err" >&2; }

# ---- the figures: the sweep's case variant is the one run, the other moves ------------------------
"$PY" - <<'PY' && ok || bad "a sweep's variants against the one run, or a structure not taking part"
import csv, json
def cand(path):
    return json.load(open(path))["candidates"][0]
def check(c, cid):
    return next(ch for ch in c["checks"] if ch["id"] == cid)
def num(text):
    return None if text == "" else float(text)
moved = {"bolts": "bolt_fatigue_damage", "radial": "raceway_pressure"}
for cy in ("computed", "measured"):
    for s in ("bolts", "radial"):
        c = "%s-%s" % (cy, s)
        run = cand("run-%s/r.json" % c)
        rows = list(csv.DictReader(open("sweep-%s/s-sweep.csv" % c)))
        assert [r["status"] for r in rows] == ["ok", "ok"] and rows[0]["chosen"] == "RACE", (c, rows)
        n = 0
        for ch in run["checks"]:
            key = next(k for k in rows[0] if k.startswith(ch["id"] + "_value"))
            want = None if ch["value"] is None else ch["value"]["value"]
            got = num(rows[0][key])
            assert got == want, (c, ch["id"], got, want)
            if want is not None:
                assert num(rows[0][ch["id"] + "_utilisation"]) == ch["utilisation"]["value"], (c, ch["id"])
                n += 1
        assert n >= 4, (c, n)  # the checks with figures were compared
        k = next(k for k in rows[0] if k.startswith(moved[s] + "_value"))
        assert num(rows[1][k]) != num(rows[0][k]), (c, "variant 1 leaves %s as it is" % moved[s])
        if s == "bolts":  # the run takes the block's forces (test_condensed_bolts.sh: they are distribution's)
            assert "flexible ring" in check(run, "bolt_force")["basis"], c
            assert any("from its condensed matrix's bolt block" in t for t in run["notes"]), (c, run["notes"])
        print("%s: sweep variant 0 = the run in %d checks; variant 1 moves %s" % (c, n, moved[s]))
flat, bed = (check(cand("run-%s/r.json" % n), "raceway_pressure")["value"]["value"] for n in ("flat", "computed-radial"))
assert abs(bed / flat - 1) > 0.01, (flat, bed)  # the radial bed takes part in the run
PY
check_report test_matrix_rings
