#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_docs.sh — the manual pages: slewlife-results(5) is the one src/cli/manpages.py generates
# from standards/results.schema.json and the CSV files the program writes, slewlife(1) the one it
# generates from src/cli/slewlife.1.md and the commands' option tables as --help prints them
# (slewlife-case(5), from the schema, is checked by readme_reference), and all three pages render without a
# warning (groff -ww, man --warnings), each command of slewlife(1) on a synopsis line of its own
# and under a heading of its own, every long option of every command's --help on the page.
# usage: test_docs.sh SLEWLIFE   (run from the source folder)
set -u
S=$1
. "$(dirname "$0")/check.sh"
python3 src/cli/manpages.py results "$S" >"$T/diff" 2>&1 && ok || { bad "slewlife-results.5 is not the generated page"; head -40 "$T/diff" >&2; }
python3 src/cli/manpages.py cmd "$S" >"$T/diff" 2>&1 && ok || { bad "slewlife.1 is not the generated page"; head -40 "$T/diff" >&2; }
# the generator refuses a note on an option no command has (a renamed option's old note)
mkdir "$T/cli" && cp src/cli/manpages.py src/cli/slewlife.1 "$T/cli/" &&
  sed 's/^\* `--full-csv`: /* `--no-such-option`: /' src/cli/slewlife.1.md >"$T/cli/slewlife.1.md"
grep -q -- '--no-such-option' "$T/cli/slewlife.1.md" && ok || bad "the made-up note was not written"
python3 "$T/cli/manpages.py" cmd "$S" >"$T/diff" 2>&1 && bad "manpages.py took a note on an option no command has" ||
  { grep -q 'no-such-option' "$T/diff" && ok || { bad "manpages.py failed without naming the option"; cat "$T/diff" >&2; }; }
for p in src/cli/slewlife.1 src/cli/slewlife-case.5 src/cli/slewlife-results.5; do
  head -1 "$p" | grep -q "SPDX-License-Identifier: Apache-2.0" && ok || bad "$p: no SPDX line"
  groff -man -Tutf8 -ww -z "$p" 2>"$T/groff.err" && [ ! -s "$T/groff.err" ] && ok || { bad "groff -ww: $p"; cat "$T/groff.err" >&2; }
  if command -v man >/dev/null 2>&1; then
    MANWIDTH=80 man --warnings -l "$p" >"$T/man.txt" 2>"$T/man.err"
    [ -s "$T/man.txt" ] && [ ! -s "$T/man.err" ] && ok || { bad "man --warnings -l: $p"; cat "$T/man.err" >&2; }
  fi
done
MANWIDTH=100 man -l src/cli/slewlife.1 >"$T/slewlife.txt" 2>/dev/null || groff -man -Tutf8 src/cli/slewlife.1 >"$T/slewlife.txt"
# every command (the list of `slewlife --help`) starts a synopsis line and has a heading of its own
cmds=$("$S" --help 2>&1 | sed -n '/^commands/,/^$/s/^  \([a-z][a-z]*\) .*/\1/p')
[ -n "$cmds" ] && ok || bad "slewlife --help lists no commands"
for c in $cmds; do
  sed -n '/^SYNOPSIS/,/^DESCRIPTION/p' "$T/slewlife.txt" | grep -q "^       slewlife $c\b" && ok || bad "slewlife.1: SYNOPSIS has no line of its own for $c"
  sed -n '/^COMMANDS/,/^OPTIONS/p' "$T/slewlife.txt" | grep -q "^       $c\b" && ok || bad "slewlife.1: COMMANDS has no heading for $c"
done
# every long option of every command's --help is in slewlife(1) (the page is generated from the
# tables --help prints; this checks the generation took every option)
for c in $cmds; do
  for o in $("$S" "$c" --help 2>&1 | grep -o -- '--[a-z][a-z-]*' | sort -u); do
    grep -q -- "$o\b" "$T/slewlife.txt" && ok || bad "slewlife.1 does not name $c's option $o"
  done
done
"$S" run --help 2>&1 | grep -q -- '--state' && ok || bad "run --help lists no --state (the options were not read)"
# the examples name files an installed user has
sed -n '/^EXAMPLES/,/^[A-Z]/p' "$T/slewlife.txt" | grep -E '(cases|tests)/[a-z]' && bad "slewlife.1: EXAMPLES name files of the source tree" || ok
# reports/README.md names every output file that slewlife-results(5) lists (generated from what
# the program writes), as CASE-NAME (run) or BASE-NAME (the studies)
for f in $(sed -n 's/^\.I \\%BASE\\-\(.*\)$/\1/p' src/cli/slewlife-results.5 | sed 's/\\-/-/g'); do
  grep -q -- "-$f\`" reports/README.md && ok || bad "reports/README.md does not name the output file BASE-$f"
done
[ "$(sed -n 's/^\.I \\%BASE\\-//p' src/cli/slewlife-results.5 | wc -l)" -ge 15 ] && ok || bad "slewlife-results.5: its file list was not read"
check_report test_docs
