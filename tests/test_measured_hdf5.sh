#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# test_measured_hdf5.sh — HDF5 measured histories whose samples are not all in the file
# itself are refused (issue 24): an external link, external raw storage, a virtual dataset
# (each of them: a FIFO hangs the reader, a short or missing file reads as zeros, and the
# SHA-256 of the case's file does not cover the data), and storage never written (unwritten
# chunks, a dataset never written: read as the fill value, zeros).  Each bad file is made by
# measured_h5gen --hole from the reference history, column M; `validate` and `run` must end
# with exit 2 and a message naming the dataset and why, within 20 s (a hang is a failure).
# usage: test_measured_hdf5.sh path/to/slewlife path/to/measured_h5gen   (from the source folder)
set -u
SL=$1
GEN=$2
. "$(dirname "$0")/check.sh"

COLS="time:s Fa:kN Fr:kN M:kN·m psi:deg slew:deg"
# the reference case reading $T/m.h5 (the units from the datasets' attributes)
sed -e "s|file=\"excavator-measured.csv\" format=\"csv\"|file=\"$T/m.h5\" format=\"hdf5\"|" \
    -e '/<column /s| unit="[^"]*"||' -e "s|\"../standards/|\"$(pwd)/standards/|" \
    cases/excavator-measured.xml > "$T/case.xml"
grep -q 'format="hdf5"' "$T/case.xml" && ok || bad "the HDF5 copy of the case was not made"

# the whole file is good: validate says so (the test's own setup holds)
"$GEN" "$T/m.h5" cases/excavator-measured.csv $COLS 2>"$T/err" && ok || { bad "measured_h5gen failed"; cat "$T/err" >&2; }
timeout 20 "$SL" validate "$T/case.xml" >/dev/null 2>"$T/err" && ok || { bad "the good HDF5 case does not validate"; cat "$T/err" >&2; }

# refused NAME WHY: validate and run of $T/case.xml end with exit 2 and "dataset 'M'" and WHY
refused() {
  for cmd in validate run; do
    rm -rf "$T/out"
    out=; [ $cmd = run ] && out="-o $T/out/m.pdf"
    timeout 20 "$SL" $cmd "$T/case.xml" $out >/dev/null 2>"$T/err"; got=$?
    if [ "$got" = 124 ]; then bad "$1: $cmd hangs"
    elif [ "$got" != 2 ]; then bad "$1: $cmd exit $got, expected 2"; cat "$T/err" >&2
    elif ! grep -q "dataset 'M'.*$2" "$T/err"; then bad "$1: $cmd does not say dataset 'M' ... $2:"; cat "$T/err" >&2
    else ok
    fi
    [ -e "$T/out/m.json" ] && bad "$1: $cmd wrote results" || ok
  done
}
# gen KIND: $T/m.h5 with column M stored as KIND
gen() { rm -f "$T/m.h5"; "$GEN" "$T/m.h5" --hole "M=$1" cases/excavator-measured.csv $COLS 2>"$T/err" && ok ||
          { bad "measured_h5gen --hole M=$1 failed"; cat "$T/err" >&2; }; }

mkfifo "$T/fifo.h5"
gen "extlink:$T/fifo.h5"; refused "an external link to a FIFO" "external link"
gen "extlink:$T/linked.h5"; refused "an external link to a regular file" "external link"
rm -f "$T/raw"; gen "external:$T/raw"; refused "external raw storage" "external"
truncate -s 4096 "$T/raw"; refused "a short external raw file" "external"
rm -f "$T/raw"; mkfifo "$T/raw"; refused "external raw storage in a FIFO" "external"
gen "virtual:$T/source.h5"; refused "a virtual dataset" "virtual"
rm -f "$T/source.h5"; refused "a virtual dataset whose source is missing" "virtual"
gen unwritten; refused "unwritten chunks" "never written"
gen empty; refused "a dataset never written" "never written"
gen short; refused "a dataset one sample shorter" "samples, dataset 'time'"
gen 2d; refused "a dataset of two dimensions" "must be one-dimensional"
gen scalar; refused "a dataset of no dimension (a scalar)" "must be one-dimensional"
# a filter this library lacks (measured_h5gen's own, id 32000): refused at the open, naming it
# (before, every read failed: exit 3, "samples 0 to 5400 cannot be read"); no plugin is loaded
gen nofilter; refused "a filter the library cannot decode" "filter 32000 (slewlife test filter), which this HDF5 library cannot decode"
# the case's file a symbolic link to a device or a FIFO: refused before any open (a FIFO without a
# writer would block), exit 3 as for a CSV history (series.h: "a file cannot be read")
rm -f "$T/m.h5" "$T/link.fifo"; mkfifo "$T/link.fifo"
for target in /dev/zero "$T/link.fifo"; do
  ln -sf "$target" "$T/m.h5"
  timeout 20 "$SL" validate "$T/case.xml" >/dev/null 2>"$T/err"; got=$?
  [ "$got" = 3 ] && grep -q "m.h5: error: not a regular file" "$T/err" && ok ||
    { bad "a link to $target: exit $got, expected 3 and 'not a regular file'"; cat "$T/err" >&2; }
  rm -f "$T/m.h5"
done
# stored otherwise but every sample in the file: read as written.  Reference: the good file's
# run (above, contiguous little-endian float64): big-endian float64, a fill value with every
# chunk written, the compact layout and one chunk larger than the data give its results exactly (the JSON without its input digests and outputs)
"$GEN" "$T/m.h5" cases/excavator-measured.csv $COLS 2>"$T/err" && ok || bad "measured_h5gen failed"
timeout 20 "$SL" run "$T/case.xml" -o "$T/good/m.pdf" >/dev/null 2>"$T/err"; [ $? -le 1 ] && ok || { bad "the good file's run failed"; cat "$T/err" >&2; }
for kind in be fill compact bigchunk; do
  gen $kind
  timeout 20 "$SL" run "$T/case.xml" -o "$T/$kind/m.pdf" >/dev/null 2>"$T/err"; [ $? -le 1 ] && ok || { bad "$kind: run failed"; cat "$T/err" >&2; }
  python3 -c '
import json, sys
def strip(p):
    j = json.load(open(p))
    for k in ("input_sha256", "outputs", "inputs", "document"): j.pop(k, None)
    for c in j.get("cycles", []): c.get("measured", {}).pop("sha256", None)
    return j
sys.exit(0 if strip(sys.argv[1]) == strip(sys.argv[2]) else 1)' "$T/good/m.json" "$T/$kind/m.json" && ok ||
    bad "$kind: the results differ from the contiguous float64 file's"
done
gen int; timeout 20 "$SL" validate "$T/case.xml" >/dev/null 2>"$T/err" && ok || { bad "int: 32-bit big-endian integers refused"; cat "$T/err" >&2; }

# a file that crashes libhdf5 1.10 itself (a SEGV in H5Lexists, found by fuzz_hdf5; kept as its
# seed tests/fuzz/seeds/hdf5-libhdf5-segv.h5): the metadata are opened in a child process first,
# so the run refuses the file (exit 2, "a damaged HDF5 file") instead of crashing (exit 139)
sed -e "s|file=\"excavator-measured.csv\" format=\"csv\"|file=\"$(pwd)/tests/fuzz/seeds/hdf5-libhdf5-segv.h5\" format=\"hdf5\"|" \
    -e 's|<column quantity="t" name="time" unit="s"/>|<column quantity="t" name="t"/>|' \
    -e 's|<column quantity="\(F[ar]\)" name="\(F[ar]\)" unit="kN"/>|<column quantity="\1" name="\2"/>|' \
    -e 's|<column quantity="M" name="M" unit="kN·m"/>|<column quantity="M" name="M"/>|' -e '/M-angle/d' \
    -e 's|<column quantity="q1" name="slew" unit="deg"/>|<column quantity="q1" name="q1"/>|' \
    -e "s|\"../standards/|\"$(pwd)/standards/|" cases/excavator-measured.xml > "$T/segv.xml"
for cmd in validate run; do
  timeout 20 "$SL" $cmd "$T/segv.xml" -o "$T/segv/s.pdf" >/dev/null 2>"$T/err"; got=$?
  [ $cmd = validate ] && { timeout 20 "$SL" validate "$T/segv.xml" >/dev/null 2>"$T/err"; got=$?; }
  [ "$got" = 2 ] && grep -q "a damaged HDF5 file" "$T/err" && ok || { bad "a file that crashes libhdf5: $cmd exit $got"; cat "$T/err" >&2; }
done

# a file of 2 MB that makes libhdf5 allocate 2 GiB (M deflate-compressed in one chunk of 2^28
# doubles, measured_h5gen --bomb): the library runs in a child process limited to 1 GiB more
# than it inherits, so validate refuses it (exit 2) and no process of it grows past 1.5 GiB
# (without the limit: exit 0 after a 2.1 GB resident set).  The refusal costs 2 to 3 s of CPU in
# either build (the library inflates half a GiB before its allocation of 1 GiB fails); the timeout only
# stops a run that hangs, and is 300 s, not 60, because a machine at a load average of 10 made
# the sanitizer build's run take more than 60 s of wall time
"$GEN" "$T/bomb.h5" --bomb 1000 2>"$T/err" && ok || { bad "measured_h5gen --bomb failed"; cat "$T/err" >&2; }
sed "s|$(pwd)/tests/fuzz/seeds/hdf5-libhdf5-segv.h5|$T/bomb.h5|" "$T/segv.xml" > "$T/bomb.xml"
python3 -c '
import resource, subprocess, sys
r = subprocess.run(["timeout", "300", sys.argv[1], "validate", sys.argv[2]], stdout=subprocess.DEVNULL, stderr=open(sys.argv[3], "w"))
# ru_maxrss of the children: the largest resident set of any descendant waited for, KiB
print(r.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss // 1024)' "$SL" "$T/bomb.xml" "$T/err" > "$T/rss"
read got rss < "$T/rss"
# (the sanitizer build's allocator aborts the child instead of failing the allocation: "its process ended")
[ "$got" = 2 ] && grep -q "bomb.h5: error: a damaged HDF5 file: \(dataset 'M': reading samples 0 to 999 takes the HDF5 library more than 1024 MiB\|the HDF5 library failed reading its samples 0 to 999 (its process ended)\)" "$T/err" && ok ||
  { bad "a file that makes libhdf5 allocate 2 GiB: exit $got"; cat "$T/err" >&2; }
[ "${rss:-9999}" -lt 1536 ] && ok || bad "a file that makes libhdf5 allocate 2 GiB: $rss MB resident (limit 1536)"

check_report test_measured_hdf5
