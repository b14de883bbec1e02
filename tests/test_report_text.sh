#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_report_text.sh — no sentence of the report disagrees with the run's results (issue 23):
# every case below switches a feature on or off (load cases, gear, VDI 2230, lubricant, raceway,
# turning torque, life basis, series rule), and for each the report's text (pdftotext) is read
# against the results JSON of the same run:
#   - "Assumptions and limits" says a feature is not checked exactly when no candidate's checks
#     (JSON ids, SL_CHECK_*) hold it, and says it is checked exactly when they do;
#   - the annex holds the raceway model, VDI 2230, the service curve, the series rule and the
#     turning torque exactly when the run used them;
#   - a_ISO "enters the life" only when the JSON's a_iso enters Lnm_life (a_iso_in_life, and
#     Lnm_life = a1 a_iso L10_life), "does not enter" otherwise; no "used in the life";
#   - the life's names are the JSON's (life_basis.Lnm_label): no L10m / Lnm / L1m on the
#     rating or service-curve basis;
#   - the candidates' s0 column is the smallest static safety of the verdict's static checks
#     with the safety its check requires (smallest_static_safety, itself checked against the
#     JSON's checks);
#   - no "permissible force 0.0 kN".
# The shipped cases' runs are the fixture case_runs' (tests/case_runs.sh, RUNS; without RUNS this
# test runs them itself): the schema test reads the same runs; the edited copies run here.
# usage: test_report_text.sh path/to/slewlife [RUNS]   (from the source folder)
set -u
SL=$1
. "$(dirname "$0")/check.sh"
export SOURCE_DATE_EPOCH=1765584000
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
SRC=$(pwd)
RUNS=${2:-}
if [ -z "$RUNS" ]; then RUNS=$T/runs; sh "$(dirname "$0")/case_runs.sh" "$SL" "$RUNS" >/dev/null || bad "case_runs.sh failed"; fi

# the edited copies: each switches one feature of the 22 t maker case (the richest) off or over
M=cases/excavator-22t-maker.xml
mkdir -p "$T/in"
sed '/<lubricant /,/\/>/d' "$M" > "$T/in/no-lubricant.xml"
sed '/<load-case /,/<\/load-case>/d' "$M" > "$T/in/no-loadcases.xml"
sed '/<gear /d' "$M" > "$T/in/no-gear.xml"
sed -e '/<vdi2230 /,/\/>/d' -e 's|<bolts count="\([0-9]*\)"|<bolts count="\1" permissible-force="170000"|' "$M" \
  > "$T/in/no-vdi2230.xml"
sed 's/ friction="[^"]*"//' "$M" > "$T/in/no-friction.xml"
NOFL='s/ life-factor="[^"]*"//'
sed -e 's/life-basis="service-curve"/life-basis="rating"/' -e "$NOFL" "$M" > "$T/in/rating-basis.xml"
sed -e 's/life-basis="service-curve"/life-basis="iso281"/' -e "$NOFL" "$M" > "$T/in/iso281-basis.xml"
sed -e 's/life-basis="service-curve"/life-basis="iso281"/' -e "$NOFL" -e 's/reliability="90"/reliability="95"/' "$M" \
  > "$T/in/iso281-r95.xml"
sed -e 's/life-basis="service-curve"/life-basis="rating"/' -e "$NOFL" -e 's/reliability="90"/reliability="99"/' "$M" \
  > "$T/in/rating-r99.xml"
# the working-cycle case (raceway, generic P0, bolts against a permissible force, details) with
# iso281 and without its lubricant; its catalogue found from the copy
W=cases/excavator-working-cycle.xml
sed -e "s|catalogue=\"../standards/|catalogue=\"$SRC/standards/|" -e 's/<duty /<duty life-basis="iso281" /' "$W" \
  > "$T/in/wc-iso281.xml"
sed -e "s|catalogue=\"../standards/|catalogue=\"$SRC/standards/|" -e '/<lubricant /,/\/>/d' "$W" > "$T/in/wc-no-lubricant.xml"
for f in "$T"/in/*.xml; do cmp -s "$f" "$M" && bad "$(basename "$f"): the edit changed nothing"; done

k=0
for CASE in cases/*.xml tests/hydraulics-case.xml tests/valid-input/*.xml "$T"/in/*.xml; do
  k=$((k + 1))
  b=$(basename "$CASE" .xml)
  if [ "$CASE" = "cases/$b.xml" ]; then # a shipped case: the fixture's run
    if [ -s "$RUNS/$b.rc" ]; then
      rc=$(cat "$RUNS/$b.rc"); cp "$RUNS/$b.err" "$T/r$k.err"
      [ ! -e "$RUNS/$b.pdf" ] || cp "$RUNS/$b.pdf" "$T/r$k.pdf"; [ ! -e "$RUNS/$b.json" ] || cp "$RUNS/$b.json" "$T/r$k.json"
    else
      rc=99; echo "not in $RUNS (the fixture case_runs)" > "$T/r$k.err"
    fi
  else
    "$SL" run "$CASE" -o "$T/r$k.pdf" --json "$T/r$k.json" >/dev/null 2>"$T/r$k.err"
    rc=$?
  fi
  if [ "$rc" -gt 1 ] || [ ! -s "$T/r$k.pdf" ]; then bad "$b: run exit $rc"; cat "$T/r$k.err" >&2; continue; fi
  ok
  pdftotext -layout "$T/r$k.pdf" "$T/r$k.txt" && ok || { bad "$b: pdftotext"; continue; }
  "$PY" - "$b" "$T/r$k.json" "$T/r$k.txt" <<'PY' && ok || bad "$b: the report's text disagrees with its results"
import json, re, sys
name, jpath, tpath = sys.argv[1:4]
r = json.load(open(jpath))
layout = open(tpath).read()
fails = []
def fail(msg): fails.append(msg)
# whitespace out: subscripts and line breaks split words in pdftotext's text
def squash(s): return re.sub(r"\s+", "", s).replace("\u2212", "-")
pages = layout.split("\f")
def page(title):
    for p in pages:
        lines = [l for l in p.splitlines() if l.strip()]
        if lines and lines[0].strip() == title:
            return squash(p)
    return None
whole = squash(layout)
cands = r.get("candidates", [])
assump = page("Assumptions and limits")
annex = page("Annex: method and sources")
if assump is None or annex is None:
    fail("no assumptions or annex page")
    assump = annex = ""
def has(t, s): return squash(s) in t
def expect(t, s, want, where):
    if has(t, s) != want:
        fail("%s %s '%s'" % (where, "lacks" if want else "says", s))
ids = [set(k["id"] for k in c["checks"] if not k.get("not_verified")) for c in cands]
def n_with(pred): return sum(1 for i, c in enumerate(cands) if pred(i, c))
N = len(cands)
# a measured cycle's ring load is the file's: no sentence of the model's for it (JSON cycles[].measured)
nm = sum(1 for c in r.get("cycles", []) if "measured" in c)
nc = len(r.get("cycles", []))
if (r["method"].startswith("ring load measured")) != (nm == nc and nm > 0):
    fail("JSON method '%s' with %d of %d cycles measured" % (r["method"], nm, nc))
expect(whole, "method ring load measured (every cycle read from its file)", nm == nc and nm > 0, "document control")
expect(assump, "Ring load: rigid bodies", nm == 0, "assumptions")
expect(assump, "Ring load of the measured cycle", nm > 0, "assumptions")
expect(annex, "Kinematics (Šalinić et al., eqs. 1–6)", nm < nc, "annex")
# a signal the run does not have (a measured cycle's FW, Q) is said so, never printed "nan" or drawn blank
if re.search(r"(?<![A-Za-z])nan(?![A-Za-z])", layout):
    fail("the report prints nan")
for m in re.finditer(r"Not measured, not computed: ([^;]*);", layout.replace("\n", " ")):
    miss = squash(m.group(1)).split(",")
    if "FW" in miss:
        expect(whole, "digging force FW (paper Fig. 5): not in the data", True, "the report")
    if "Q1" in miss:
        expect(whole, "slew drive torque Q1: not in the data", True, "the report")
# the shipped measured case gives Fa, Fr and M (its CSV has no lambda columns): lambda2 is the loader's
# 0, said so, never plotted as the paper's measured force (cases/excavator-measured.xml's <column>s)
if name == "excavator-measured":
    expect(whole, "(measured) — λ2 = 0 taken, not measured", True, "the cycle pages")
    expect(whole, "(measured) — λ2, force R* along", False, "the cycle pages")
    expect(whole, "(measured) — λ1 = Fr as measured, along O*ξ*", True, "the cycle pages")
    # and in the table of peak values, its rows marked and the legend saying why (its file has M's angle)
    expect(whole, "λ2 kN (0 taken)", True, "the peak values")
    expect(whole, "λ1 kN (= Fr)", True, "the peak values")
    expect(whole, "the file gives Fr without its direction, taken along O*ξ*.", True, "the peak values")
    expect(whole, "λ4 kN·m (0 taken)", False, "the peak values")
# a computed cycle's lambdas are the kernel's: none marked as taken
if nm == 0:
    expect(whole, "(0 taken)", False, "the peak values")
# a count of one in the plural ("1 phases", "chosen of 1 candidates"): never
m = re.search(r"(?<![0-9.,])1 (phases|candidates|rows|slices|cycles|states|bodies|values|variants)\b", layout)
if m:
    fail("the report says '%s'" % m.group(0))
# sentences that contradicted the results before: never
for s in ("1 when κ < 0.1", "Test and overload cases: only the working cycles given are checked",
          "used in the life", "permissible force 0.0 kN", "Turning torque, seals, wear and fretting life: only flagged",
          "no friction coefficient given, or a cycle without"):
    expect(whole, s, False, "the report")
if N:
    # a bolt endurance of 0 (JSON: bolt_endurance, verified, value 0) says why on the verdict page
    def endurance_zero(c):
        return any(k["id"] == "bolt_endurance" and not k.get("not_verified") and k["value"]["value"] == 0
                   for k in c["checks"])
    ez = n_with(lambda i, c: endurance_zero(c))
    if ez in (0, N):
        expect(whole, "bolt endurance (VDI 2230) 0:", ez == N, "the verdict's notes")
    # load cases
    lc = n_with(lambda i, c: "loadcase_static_safety" in ids[i])
    expect(assump, "Load cases (test, overload and extreme cases)", lc > 0, "assumptions")
    expect(assump, "Test and overload cases (and tipping, breakout, impact): not checked", lc == 0, "assumptions")
    # gear
    g = n_with(lambda i, c: "gear_tangential_force" in ids[i])
    expect(assump, "Ring gear: the peak tangential force per pinion", g > 0, "assumptions")
    expect(assump, "The ring gear: not checked", g < N, "assumptions")
    expect(annex, "Ring gear (for", g > 0, "annex")
    expect(assump, "tooth force collective against the maker's normal force",
           n_with(lambda i, c: "gear_normal_force" in ids[i]) > 0, "assumptions")
    # turning torque: computed exactly where the JSON has it
    t = n_with(lambda i, c: "turning_torque_max" in c)
    expect(assump, "Turning torque: Rothe Erde's friction torque", t > 0, "assumptions")
    expect(assump, "Turning (friction) torque: not computed", t < N, "assumptions")
    expect(annex, "Turning torque (for", t > 0, "annex")
    # bolts: VDI 2230 and the permissible force
    v = n_with(lambda i, c: "bolt_working_stress" in ids[i])
    expect(assump, "Fixing bolts by VDI 2230 (working stress R8", v > 0, "assumptions")
    expect(annex, "VDI 2230 Part 1 (for", v > 0, "annex")
    bf = n_with(lambda i, c: "bolt_force" in ids[i])
    expect(assump, "Fixing bolts: the most loaded bolt against its permissible force", bf > 0, "assumptions")
    nb = n_with(lambda i, c: not ({"bolt_force", "bolt_working_stress", "bolt_static_safety"} & ids[i]))
    expect(assump, "Fixing bolts: not checked", nb > 0, "assumptions")
    # the raceway load distribution: the balls' (rigid or flexible rings) and the rollers'
    rw = n_with(lambda i, c: "raceway" in c)
    rr = n_with(lambda i, c: "roller_raceway" in c)
    fl = n_with(lambda i, c: "flexible" in c.get("raceway", {}))
    none = n_with(lambda i, c: "raceway" not in c and "roller_raceway" not in c)
    expect(assump, "Raceway load distribution (pressure, truncation", rw + rr > 0, "assumptions")
    expect(assump, "the raceway's contact pressure: not computed", none > 0, "assumptions")
    expect(annex, "Raceway load distribution (for", rw > 0, "annex")
    expect(assump, "(rigid rings, exact Hertz): every static check", rw - fl > 0, "assumptions")
    expect(assump, "on the flexible rings of the <structure> (exact Hertz)", fl > 0, "assumptions")
    expect(annex, "are re-solved on the flexible rings", fl > 0, "annex")
    expect(assump, "Roller raceway load distribution for", rr > 0, "assumptions")
    expect(annex, "Roller raceway load distribution (for", rr > 0, "annex")
    # the bolts on the flexible ring of a <structure> (JSON raceway.flexible.bolts)
    fb = n_with(lambda i, c: bool(c.get("raceway", {}).get("flexible", {}).get("bolts")))
    rb = n_with(lambda i, c: "bolt_force" in ids[i] and not c.get("raceway", {}).get("flexible", {}).get("bolts"))
    expect(assump, "the most loaded bolt of a rigid ring against the permissible force", rb > 0, "assumptions")
    expect(assump, "on the flexible ring of the <structure>: the working force", fb > 0, "assumptions")
    nv = n_with(lambda i, c: any(k["id"] == "raceway_truncation" and k.get("not_verified") for k in c["checks"]))
    expect(assump, "Raceway truncation and case depth: not verified", nv > 0, "assumptions")
    # the series' static rule on the maker's curve, and the generic P0
    sr = n_with(lambda i, c: any("by the rule of series" in k["basis"] for k in c["checks"] if k["id"] == "static_safety"))
    expect(annex, "Static rule of the maker's series", sr > 0, "annex")
    # the annex's generic P0 is each closed-form check's own (its basis in the JSON), never the ball's on a roller
    p0s = set()
    for c in cands:
        for k in c["checks"]:
            m = re.search(r"generic P0 = (\|Fa\| \+ [0-9.]+ M/Dpw( \+ [0-9.]+ Fr)?)", k["basis"]) \
                if k["id"] == "static_safety" else None
            if m: p0s.add(m.group(1))
    if (len(p0s) > 0) != (sr < N):
        fail("JSON: generic P0 bases %s with %d of %d on the series rule" % (sorted(p0s), sr, N))
    for f in p0s:
        expect(annex, "the generic P0 = " + f + " (", True, "annex")
    expect(annex, "the generic P0 = |Fa| + 4.37", any("4.37" in f for f in p0s), "annex")
    # the life basis, the life's names and a_ISO
    basis = cands[0]["life_basis"]
    sv = n_with(lambda i, c: "service_life" in ids[i])
    if (sv > 0) != (basis["basis"] == "service-curve"):
        fail("JSON: service_life checks %d with life basis %s" % (sv, basis["basis"]))
    expect(assump, "Life by the maker's service-life curve", sv > 0, "assumptions")
    expect(annex, "Service life (life basis service-curve", sv > 0, "annex")
    expect(assump, "The verdict's life: the maker's service-life curve", basis["basis"] == "service-curve", "assumptions")
    expect(assump, "(life basis rating, as slewing-ring makers rate)", basis["basis"] == "rating", "assumptions")
    expect(assump, "(life basis iso281)", basis["basis"] == "iso281", "assumptions")
    lube = "lubrication" in cands[0]
    # a_ISO's x: the divisor the run applied, from the JSON's e_C Cu / (x Pe) (ISO 281: thrust ball 3,
    # thrust roller 2.5, radial form 1), never "3 or 2.5"
    expect(whole, "(3 or 2.5)", False, "the report")
    shown = [c for c in cands if c["name"] == r.get("chosen_bearing")] or cands[:1]
    lu = shown[0].get("lubrication")
    if lu and lu["x"]["value"]:
        dv = lu["e_C"]["value"] * shown[0]["ratings"]["Cu"]["value"] / (lu["x"]["value"] * shown[0]["equivalent_load"]["value"])
        want = {3.0: "x = eCCu/(3 P)", 2.5: "x = eCCu/(2.5 P)", 1.0: "x = eCCu/P ="}.get(round(dv * 2) / 2)
        if want is None:
            fail("JSON: x = e_C Cu / (%.4g Pe): no ISO 281 form" % dv)
        else:
            expect(whole, want, True, "the lubrication page")
    # the film's element load is named as DG03's closed form (not the distribution's Q_max), and is a
    # roller's on a roller bearing (JSON: the shown candidate's type, lubrication.h_min)
    if lu and lu["h_min"]["value"]:
        roller = "roller" in shown[0]["type"]
        expect(whole, "Film of the most loaded %s (Q = " % ("roller" if roller else "ball"), True, "the lubrication page")
        expect(whole, "Film of the most loaded %s (Q = " % ("ball" if roller else "roller"), False, "the lubrication page")
        expect(whole, "NREL DG03 App. B's closed form", True, "the lubrication page")
    expect(assump, "Lubrication: not checked", not lube, "assumptions")
    expect(annex, "Lubrication: log log", lube, "annex")
    for c in cands:
        L10, Lnm, a1, aiso = (c[k]["value"] for k in ("L10_life", "Lnm_life", "a1", "a_iso"))
        inlife = c["life_basis"]["a_iso_in_life"]
        if L10 is not None and Lnm is not None:
            if inlife and abs(Lnm - a1 * aiso * L10) > 1e-9 * Lnm:
                fail("JSON %s: a_iso_in_life but Lnm != a1 a_iso L10" % c["name"])
            if not inlife and abs(Lnm - a1 * L10) > 1e-9 * Lnm:
                fail("JSON %s: a_iso not in the life but Lnm != a1 L10" % c["name"])
        if inlife != (c["life_basis"]["basis"] == "iso281" and "lubrication" in c):
            fail("JSON %s: a_iso_in_life %s on basis %s" % (c["name"], inlife, c["life_basis"]["basis"]))
        rel = r["duty"]["reliability"]["value"]
        want = "L%s%s" % (("%.3g" % (100 - rel)), "m" if inlife else "")
        if c["life_basis"]["Lnm_label"] != want:
            fail("JSON %s: Lnm_label %s, ISO 281 names it %s" % (c["name"], c["life_basis"]["Lnm_label"], want))
    inlife = cands[0]["life_basis"]["a_iso_in_life"]
    expect(whole, "aISO enters the life", inlife, "the report")
    expect(whole, "aISO is information only: it does not enter the life", lube and not inlife, "the report")
    expect(whole, "aISO not computed (no <lubricant>)", not lube, "the report")
    label = cands[0]["life_basis"]["Lnm_label"]
    expect(whole, "%s = a1 aISO L10" % label if inlife else "%s = a1 L10" % label, True, "the report")
    if not inlife:
        for bad_label in ("L10m", "Lnm", "L1m", "L5m", "L10m="):
            if bad_label != label:
                expect(whole, bad_label, False, "the report (life basis %s)" % basis["basis"])
    # the s0 column: the smallest of the verdict's static checks, with its requirement
    for c in cands:
        sm = c["smallest_static_safety"]
        statics = [k for k in c["checks"] if k["id"] in ("static_safety", "loadcase_static_safety", "raceway_pressure")
                   and not k.get("cross_check") and not k.get("not_verified")]
        if not statics:
            if sm is not None: fail("JSON %s: smallest_static_safety without a static check" % c["name"])
            continue
        low = min(statics, key=lambda k: float("inf") if k["value"]["value"] is None else k["value"]["value"])
        if sm is None or sm["safety"]["value"] != low["value"]["value"] or sm["required"]["value"] != low["limit"]["value"] \
                or sm["check"] != low["id"] or sm["name"] != low["name"]:
            fail("JSON %s: smallest_static_safety %s, the checks' smallest %s" % (c["name"], sm, low["name"]))
            continue
        # the report's 3 significant digits (rpt_fmt_sig keeps trailing zeros: 13.0, 3.80) / the requirement
        s0 = ("%#.3g" % sm["safety"]["value"]).rstrip(".") if sm["safety"]["value"] is not None else "no load"
        cell = "%s / %.3g" % (s0, sm["required"]["value"])
        rows = [l for l in layout.splitlines() if re.match(r"\s*%s\s" % re.escape(c["name"]), l) and "/" in l]
        if not any(cell in l for l in rows):
            fail("candidates table: %s lacks s0 '%s'" % (c["name"], cell))
for f in fails:
    print("%s: %s" % (name, f), file=sys.stderr)
sys.exit(1 if fails else 0)
PY
  mkdir -p "$T/schema" && cp "$T/r$k.json" "$T/schema/$k-$b.json" # against the schema below
done
# every run's results JSON against the schema, in one process (one per run was 0.6 s of CPU each,
# jsonschema's import and the schema's own check: most of this test's time); a failure names the
# file, K-CASE.json
"$PY" tests/validate_results.py standards/results.schema.json "$T"/schema/*.json >/dev/null 2>"$T/err" \
  && ok || { bad "a results JSON does not follow standards/results.schema.json"; cat "$T/err" >&2; }
[ "$(ls "$T/schema" | wc -l)" = "$k" ] && ok || bad "$(ls "$T/schema" | wc -l) results JSONs against the schema of $k runs"
check_report test_report_text
