#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# run.sh — the corpus of bad inputs: every file here must be refused with exactly the
# message in NAME.expected (first line: the exit status; then the stderr text), in bounded
# time.  *.xml go through `slewlife validate` and again through `slewlife run` (into a
# scratch folder), which must refuse them the same way unless NAME.run.expected holds what
# `run` must say instead (a case that validates but that the kernel or the sizing refuses:
# then `validate` may accept it, NAME.expected saying so);
# *.csv go through `slewlife rainflow` (with the extra arguments of NAME.args when present).  Generated here as well, because they are too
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

# the CPU milliseconds (user + sys) of this shell's finished children so far into $cpu_ms (the POSIX
# `times`, second line: XmY.Zs each): the bound below is on CPU, so that a loaded machine does not fail
# it (`times` in this shell itself, not in a command substitution's subshell: that one has no children);
# parsed by the shell itself, not by an awk and a cat for each reading (4 processes fewer for each
# of the 480 commands: 33.9 s of CPU on average in the release build, 31.1 after)
to_ms() { # XmY.Zs: its milliseconds added to cpu_ms
  v=${1%s}; min=${v%%m*}; v=${v#*m}; sec=${v%%.*}; frac=0
  case $v in *.*) frac=${v#*.} ;; esac
  frac="${frac}000"; frac=${frac%"${frac#???}"}
  while :; do case $frac in 0?*) frac=${frac#0} ;; *) break ;; esac; done
  cpu_ms=$((cpu_ms + (min * 60 + sec) * 1000 + frac))
}
children_cpu() {
  times >"$T/times"
  { read -r _ _; read -r user sys; } <"$T/times"
  cpu_ms=0; to_ms "$user"; to_ms "$sys"
}

# one input through one command: compare with its expected file (or write it with --update);
# at most 20 s of CPU (timeout: 60 s of wall time, a hang)
try() { # name expected-file command...
  name=$1; expected=$2; shift 2
  children_cpu; start_ms=$cpu_ms
  timeout 60 "$SL" "$@" >/dev/null 2>"$T/err"
  status=$?
  children_cpu; took_ms=$((cpu_ms - start_ms))
  { echo "exit $status"; sed "s|$T|TMP|g" "$T/err"; } > "$T/got"
  if [ "$UPDATE" = --update ]; then
    cp "$T/got" "$expected"
    return
  fi
  n=$((n + 1))
  if [ ! -f "$expected" ]; then
    echo "FAIL: $name: no $expected" >&2; fail=$((fail + 1))
  elif ! cmp -s "$T/got" "$expected"; then
    echo "FAIL: $name ($1):" >&2; diff "$expected" "$T/got" >&2; fail=$((fail + 1))
  elif [ "$status" != 2 ] && [ "$status" != 3 ] &&
       ! { [ "$1" = validate ] && [ "$status" = 0 ] && [ -f "$DIR/$name.run.expected" ]; }; then
    echo "FAIL: $name ($1): exit $status is not a refusal" >&2; fail=$((fail + 1))
  elif [ "$took_ms" -gt 20000 ]; then
    echo "FAIL: $name ($1): took $took_ms ms of CPU" >&2; fail=$((fail + 1))
  fi
}

mkdir "$T/out"
for f in "$DIR"/*.xml "$DIR"/*.csv "$T"/*.xml; do
  name=$(basename "$f")
  expected="$DIR/$name.expected"
  case "$f" in
    *.xml)
      try "$name" "$expected" validate "$f"
      run_expected="$DIR/$name.run.expected"
      [ -f "$run_expected" ] || run_expected=$expected
      [ "$UPDATE" = --update ] && [ ! -f "$DIR/$name.run.expected" ] && continue
      try "$name" "$run_expected" run "$f" -o "$T/out/report.pdf"
      [ -z "$(ls -A "$T/out")" ] || { echo "FAIL: $name: a refused run left $(ls -A "$T/out")" >&2; fail=$((fail + 1)); rm -rf "$T/out"/* "$T/out"/.[!.]*; } ;;
    *.csv)
      set -- rainflow "$f" -o "$T/cycles.csv"; [ -f "$f.args" ] && set -- "$@" $(cat "$f.args")
      try "$name" "$expected" "$@" ;;
  esac
done
[ -f "$T/cycles.csv" ] && { echo "FAIL: a refused CSV left an output behind" >&2; fail=$((fail + 1)); }
echo "bad-input: $((n - fail)) of $n inputs refused as expected"
[ "$fail" = 0 ]
