#!/bin/sh
# run.sh — the corpus of bad inputs: every file here must be refused with exactly the
# message in NAME.expected (first line: the exit status; then the stderr text), in bounded
# time.  *.xml go through `slewlife validate`, *.csv through `slewlife rainflow` (with the
# extra arguments of NAME.args when present).  Generated here as well, because they are too
# big to keep: 10^5 levels of nesting, a 65 MiB text node (over the size limit), and a
# 12 MB file with one long text node under the limit.
# usage: run.sh path/to/slewlife [--update]   (from the source folder)
set -u
SL=$1
UPDATE=${2:-}
DIR=tests/bad-input
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
n=0

# generated inputs
python3 - "$T" <<'PY' 2>/dev/null || {
import sys
t = sys.argv[1]
open(t + "/deep-nesting.xml", "w").write('<dutycycle xmlns="urn:slewlife:dutycycle:1" name="x">' + "<a>" * 100000 + "</a>" * 100000 + "</dutycycle>")
with open(t + "/oversized.xml", "w") as f:
    f.write('<dutycycle xmlns="urn:slewlife:dutycycle:1" name="x">')
    f.write("x" * (65 * 1024 * 1024))
    f.write("</dutycycle>")
with open(t + "/long-text-node.xml", "w") as f:
    f.write('<dutycycle xmlns="urn:slewlife:dutycycle:1" name="x"><machine><ring-to-slew-axis>')
    f.write("0 " * (6 * 1000 * 1000))
    f.write("</ring-to-slew-axis></machine></dutycycle>")
PY
  # without python3: the same with the shell tools
  { printf '<dutycycle xmlns="urn:slewlife:dutycycle:1" name="x">'; yes '<a>' | head -n 100000 | tr -d '\n'; yes '</a>' | head -n 100000 | tr -d '\n'; printf '</dutycycle>'; } > "$T/deep-nesting.xml"
  { printf '<dutycycle xmlns="urn:slewlife:dutycycle:1" name="x">'; head -c 68157440 /dev/zero | tr '\0' x; printf '</dutycycle>'; } > "$T/oversized.xml"
  { printf '<dutycycle xmlns="urn:slewlife:dutycycle:1" name="x"><machine><ring-to-slew-axis>'; yes 0 | head -n 6000000 | tr '\n' ' '; printf '</ring-to-slew-axis></machine></dutycycle>'; } > "$T/long-text-node.xml"
}

for f in "$DIR"/*.xml "$DIR"/*.csv "$T"/*.xml; do
  name=$(basename "$f")
  case "$f" in
    *.xml) set -- validate "$f" ;;
    *.csv) set -- rainflow "$f" -o "$T/cycles.csv"; [ -f "$f.args" ] && set -- "$@" $(cat "$f.args") ;;
  esac
  start=$(date +%s)
  timeout 60 "$SL" "$@" >/dev/null 2>"$T/err"
  status=$?
  took=$(( $(date +%s) - start ))
  { echo "exit $status"; sed "s|$T|TMP|g" "$T/err"; } > "$T/got"
  expected="$DIR/$name.expected"
  if [ "$UPDATE" = --update ]; then
    cp "$T/got" "$expected"
    continue
  fi
  n=$((n + 1))
  if [ ! -f "$expected" ]; then
    echo "FAIL: $name: no $expected" >&2; fail=$((fail + 1))
  elif ! cmp -s "$T/got" "$expected"; then
    echo "FAIL: $name:" >&2; diff "$expected" "$T/got" >&2; fail=$((fail + 1))
  elif [ "$status" != 2 ] && [ "$status" != 3 ]; then
    echo "FAIL: $name: exit $status is not a refusal" >&2; fail=$((fail + 1))
  elif [ "$took" -gt 20 ]; then
    echo "FAIL: $name: took $took s" >&2; fail=$((fail + 1))
  fi
done
[ -f "$T/cycles.csv" ] && { echo "FAIL: a refused CSV left an output behind" >&2; fail=$((fail + 1)); }
echo "bad-input: $((n - fail)) of $n inputs refused as expected"
[ "$fail" = 0 ]
