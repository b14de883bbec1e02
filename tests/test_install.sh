#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_install.sh — the installed package: `cmake --install` into a staging folder (as
# `make install DESTDIR=... PREFIX=...` does), then the installed program run from outside
# the source tree on the installed examples, its three man pages rendered by man without
# warnings, their EXAMPLES naming installed files, the pkg-config file naming the install
# prefix and linking exactly the archives installed, the one public header slewlife.h (and the
# status.h it needs) installed and no internal one, and a C program on it built against the
# installed library through pkg-config and through CMake's find_package and run on an installed
# example: its choice, verdict, every candidate's figures and checks are those of the installed
# program's JSON for that case (read by Python's json module, compared to the last bit).
# usage: test_install.sh BUILD_DIR [EXTRA_CFLAGS]   (run from the source folder; the flags of
#        a sanitizer build, whose installed archives are instrumented)
set -u
B=$(cd "$1" && pwd)
EXTRA=${2:-}
SRC=$(pwd)
. "$(dirname "$0")/check.sh"
STAGE=$T/stage
PREFIX=/opt/slewlife-test
DESTDIR=$STAGE cmake --install "$B" --prefix "$PREFIX" >"$T/install.log" 2>&1 && ok || { bad "cmake --install failed"; cat "$T/install.log" >&2; }
ROOT=$STAGE$PREFIX
for f in bin/slewlife share/man/man1/slewlife.1 share/man/man5/slewlife-case.5 share/man/man5/slewlife-results.5 \
         include/slewlife/slewlife.h include/slewlife/status.h \
         share/doc/slewlife/LICENSE share/doc/slewlife/README.md share/slewlife/catalogue-sample.xml \
         share/slewlife/dutycycle.xsd share/doc/slewlife/standards/catalogue-sample.xml \
         share/doc/slewlife/examples/excavator-working-cycle.xml share/doc/slewlife/examples/excavator-22t-maker.xml \
         share/doc/slewlife/examples/excavator-40t-roller.xml share/doc/slewlife/standards/catalogue-sample-roller.xml \
         share/doc/slewlife/examples/excavator-measured.xml share/doc/slewlife/examples/excavator-measured.csv \
         share/doc/slewlife/examples/salinic-digging.xml share/doc/slewlife/examples/salinic-digging-rest-to-rest.xml \
         share/doc/slewlife/examples/excavator-working-cycle-soil.xml share/doc/slewlife/examples/salinic-digging-soil.xml \
         share/doc/slewlife/examples/hydraulics-case.xml share/doc/slewlife/examples/fleet-case.xml \
         share/doc/slewlife/examples/my-excavator.xml; do
  [ -f "$ROOT/$f" ] && ok || bad "not installed: $f"
done
# the ten stage archives the README names, and no other
for stage in base kernel rainflow bearing lubrication fatigue input analysis present study; do
  ls "$ROOT"/lib*/libslewlife_$stage.a >/dev/null 2>&1 && ok || bad "not installed: libslewlife_$stage.a"
done
# the installed API is slewlife.h alone (with status.h): no stage's header
[ "$(ls "$ROOT/include/slewlife" | tr '\n' ' ')" = "slewlife.h status.h " ] && ok || bad "installed headers: $(ls "$ROOT/include/slewlife")"
[ "$(ls "$ROOT"/lib*/libslewlife*.a | wc -l)" = 10 ] && ok || bad "installed archives: $(ls "$ROOT"/lib*/libslewlife*.a)"
PC=$(ls -d "$ROOT"/lib*/pkgconfig | head -1)
[ -f "$PC/slewlife.pc" ] && ok || bad "not installed: slewlife.pc"
# the .pc names the prefix it is installed under (not the configured one), as pkg-config reads
# it (no --define-variable)
export PKG_CONFIG_PATH="$PC" PKG_CONFIG_SYSROOT_DIR=
[ "$(pkg-config --variable=prefix slewlife 2>&1)" = "$PREFIX" ] && ok || bad "slewlife.pc: prefix is '$(pkg-config --variable=prefix slewlife 2>&1)', not $PREFIX"
grep -q "^prefix=$PREFIX\$" "$PC/slewlife.pc" && ok || bad "slewlife.pc: no line prefix=$PREFIX"
# its Libs link exactly the archives installed
libs=$(sed -n 's/^Libs: //p' "$PC/slewlife.pc" | tr ' ' '\n' | sed -n 's/^-l\(slewlife.*\)/lib\1.a/p' | sort)
have=$(cd "$(dirname "$(ls "$ROOT"/lib*/libslewlife_base.a)")" && ls libslewlife*.a | sort)
[ "$libs" = "$have" ] && ok || bad "slewlife.pc links '$libs', installed are '$have'"

# the program, run from elsewhere on the installed examples as they are (they name the sample
# catalogue installed beside them, the measured one its history)
EX=$ROOT/share/doc/slewlife/examples
mkdir "$T/elsewhere"
(cd "$T/elsewhere" && "$ROOT/bin/slewlife" run "$EX/excavator-working-cycle.xml" -o out/case.pdf >/dev/null 2>"$T/err")
[ -s "$T/elsewhere/out/case.pdf" ] && [ -s "$T/elsewhere/out/case.json" ] && ok || { bad "the installed program did not run an installed example"; cat "$T/err" >&2; }
for x in "$EX"/*.xml; do
  "$ROOT/bin/slewlife" validate -q "$x" 2>"$T/err" && ok || { bad "installed example $(basename "$x") does not validate"; cat "$T/err" >&2; }
done
"$ROOT/bin/slewlife" --version | grep -q "Apache-2.0" && ok || bad "--version does not name the licence"

# the man pages render without warnings; EXAMPLES of slewlife(1) name installed examples
if command -v man >/dev/null 2>&1; then
  for p in man1/slewlife.1 man5/slewlife-case.5 man5/slewlife-results.5; do
    MANWIDTH=80 man --warnings -l "$ROOT/share/man/$p" >"$T/man.txt" 2>"$T/man.err"
    [ -s "$T/man.txt" ] && [ ! -s "$T/man.err" ] && ok || { bad "man -l $p: warnings or no output"; cat "$T/man.err" >&2; }
  done
  MANWIDTH=80 man -l "$ROOT/share/man/man1/slewlife.1" >"$T/man.txt" 2>/dev/null
  grep -q "EXIT STATUS" "$T/man.txt" && grep -q "SOURCE_DATE_EPOCH" "$T/man.txt" && ok || bad "man page: sections missing"
  used=$(sed -n '/^EXAMPLES/,/^SOURCES/p' "$T/man.txt" | grep -o '\$D/[A-Za-z0-9._-]*' | sort -u)
  [ -n "$used" ] && ok || bad "slewlife.1: EXAMPLES name no example"
  for u in $used; do
    [ -f "$EX/${u#\$D/}" ] && ok || bad "slewlife.1: EXAMPLES name $u, which is not installed"
  done
fi

# a C program on the installed header alone (-Werror, C11): the choice, the verdict, every
# candidate's figures and checks, as %.17g (Python's '%.17g' prints the same digits)
cat > "$T/size.c" <<'C'
#include <stdio.h>
#include <slewlife/slewlife.h>
int main(int argc, char **argv)
{
    sl_diag_t diag;
    sl_case_t *c = argc == 3 ? sl_case_load(argv[1], &diag) : NULL;
    sl_result_t *r = c ? sl_result_run(c, &diag) : NULL;
    if (!r) {
        fprintf(stderr, "%s: %s\n", diag.file, diag.message);
        sl_case_free(c);
        return 2;
    }
    long k = sl_result_chosen(r);
    printf("chosen %s\nverdict %s\n", k >= 0 ? sl_result_candidate(r, (size_t)k) : "none",
           sl_result_verdict(r) == SL_OK ? "pass" : "fail");
    for (size_t b = 0; b < sl_result_candidates(r); b++) {
        sl_candidate_view_t v;
        if (sl_result_candidate_view(r, b, &v) != SL_OK)
            return 4;
        printf("candidate %s %d %zu %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", v.name, v.pass, v.not_verified,
               v.pitch_diameter, v.static_safety, v.smallest_static_safety, v.equivalent_load, v.l10_life,
               v.lnm_life, (double)sl_result_checks(r, b));
        for (size_t i = 0; i < sl_result_checks(r, b); i++) {
            sl_check_view_t x;
            if (sl_result_check(r, b, i, &x) != SL_OK)
                return 4;
            printf("check %s %s %d %d %d %.17g %.17g %.17g\n", x.id, x.unit, x.pass, x.not_verified, x.in_verdict,
                   x.value, x.limit, x.utilisation);
        }
    }
    int st = sl_result_write_into(r, argv[2], &diag);
    sl_result_free(r);
    sl_case_free(c);
    return st;
}
C
# the same lines from the program's JSON
cat > "$T/want.py" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
def num(q, missing):
    return missing if q is None or q['value'] is None else q['value']
f = lambda x: '%.17g' % x
print('chosen', d['chosen_bearing'] or 'none')
print('verdict', 'pass' if d['verdict'] == 'pass' else 'fail')
for c in d['candidates']:
    s = c['smallest_static_safety']
    print('candidate', c['name'], int(c['pass']), c['not_verified'], f(c['pitch_diameter']['value']),
          f(num(c['static_safety'], float('inf'))), f(s['safety']['value'] if s else float('nan')),
          f(c['equivalent_load']['value']), f(num(c['L10_life'], float('inf'))), f(num(c['Lnm_life'], float('inf'))),
          f(len(c['checks'])))
    for k in c['checks']:
        nv = int(k.get('not_verified', False))
        miss = float('nan') if nv else float('inf')
        print('check', k['id'], k['value']['unit'], int(k['pass'] and not nv), nv, int(not k.get('cross_check', False)),
              f(num(k['value'], miss)), f(num(k['limit'], miss)), f(num(k['utilisation'], miss)))
PY
# (staged, not yet at the prefix: the build reads the files where they are)
flags=$(pkg-config --define-variable=prefix="$ROOT" --cflags --libs slewlife 2>"$T/err") && ok || { bad "pkg-config slewlife"; cat "$T/err" >&2; }
cc -std=c11 -Wall -Wextra -Werror $EXTRA -o "$T/size" "$T/size.c" $flags 2>"$T/err" && ok || { bad "building slewlife.h against the installed library"; cat "$T/err" >&2; }
(cd "$T/elsewhere" && "$T/size" "$EX/excavator-working-cycle.xml" api-out >"$T/got" 2>"$T/err") && ok || { bad "the slewlife.h program failed"; cat "$T/err" >&2; }
(cd "$T/elsewhere" && "$ROOT/bin/slewlife" run -q "$EX/excavator-working-cycle.xml" -o cli-out.pdf >/dev/null 2>&1)
python3 "$T/want.py" "$T/elsewhere/cli-out.json" >"$T/want" 2>"$T/err" && ok || { bad "reading the program's JSON"; cat "$T/err" >&2; }
# the shipped case's choice (test_api: SL4P-1120), then every line the same
grep -qx "chosen SL4P-1120" "$T/want" && [ "$(grep -c '^candidate ' "$T/want")" -gt 1 ] && [ "$(grep -c '^check ' "$T/want")" -gt 10 ] \
  && ok || bad "the program's JSON: no choice SL4P-1120 or too few candidates and checks"
diff "$T/want" "$T/got" >"$T/diff" && ok || { bad "slewlife.h's figures differ from the program's JSON"; head -20 "$T/diff" >&2; }
# written into the folder under the case's name, as the program's JSON
for x in pdf json; do
  [ -s "$T/elsewhere/api-out/excavator-working-cycle.$x" ] && ok || bad "slewlife.h wrote no $x into api-out/"
done
cmp -s "$T/elsewhere/api-out/excavator-working-cycle-checks.csv" "$T/elsewhere/cli-out-checks.csv" && ok \
  || bad "slewlife.h's checks CSV differs from the program's"

# and through CMake's find_package
mkdir -p "$T/cm"
cp "$T/size.c" "$T/cm/size.c"
cat > "$T/cm/CMakeLists.txt" <<'CM'
cmake_minimum_required(VERSION 3.18)
project(size C)
find_package(slewlife REQUIRED)
add_executable(size size.c)
target_link_libraries(size PRIVATE slewlife::slewlife_core)
CM
cmake -S "$T/cm" -B "$T/cm/build" -DCMAKE_PREFIX_PATH="$ROOT" -DCMAKE_C_FLAGS="$EXTRA" \
  -DCMAKE_EXE_LINKER_FLAGS="$EXTRA" >"$T/cm.log" 2>&1 && cmake --build "$T/cm/build" >>"$T/cm.log" 2>&1 \
  && ok || { bad "find_package(slewlife)"; tail -20 "$T/cm.log" >&2; }
(cd "$T/elsewhere" && "$T/cm/build/size" "$EX/excavator-working-cycle.xml" cm-out >"$T/got-cm" 2>/dev/null)
cmp -s "$T/got" "$T/got-cm" && ok || bad "the find_package program gives other figures"
# every source file names its licence (SPDX), and the licence is the Apache License 2.0
for f in $(find "$SRC/src" "$SRC/tests" -name '*.c' -o -name '*.h' -o -name '*.sh' -o -name '*.py' | grep -v /bad-input/) \
         "$SRC/CMakeLists.txt" "$SRC/Makefile" "$SRC/.ci/run"; do
  head -3 "$f" | grep -q "SPDX-License-Identifier: Apache-2.0" || bad "no SPDX identifier in ${f#$SRC/}"
done
ok
grep -q "Apache License" "$SRC/LICENSE" && grep -q "Version 2.0, January 2004" "$SRC/LICENSE" && ok || bad "LICENSE is not the Apache License 2.0"
check_report test_install
