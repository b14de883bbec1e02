# SPDX-License-Identifier: Apache-2.0
"""mutations.py — the one rule of tests/mutations.txt, shared by tests/mutate.sh and its test.

  python3 tests/mutations.py check [LIST]        every line of LIST (default tests/mutations.txt)
                                                 is FILE<TAB>FIND<TAB>REPLACE<TAB>NAME, FILE exists
                                                 (relative to the repository root), FIND occurs in
                                                 it exactly once, and the NAMEs are distinct; exit 1
                                                 naming each line that breaks the rule
  python3 tests/mutations.py apply FILE FIND REPL  replace the one occurrence of FIND in FILE; exit 3
                                                 (printing the count) when there is not exactly one
  python3 tests/mutations.py plan BUILD FILE NAME  the stages of tests/mutate.sh's run for the mutation
                                                 NAME of FILE: one line each, "REGEX<TAB>TARGETS<TAB>STOP<TAB>TIMEOUT"
                                                 (the ctest -R of its tests, the executables they run,
                                                 1 = --stop-on-failure, ctest --timeout or 0); env
                                                 MUTATE_LABELS, MUTATE_FIRST, MUTATE_SLOW, MUTATE_QUICK,
                                                 MUTATE_CACHE (as mutate.sh); FILE and NAME "-":
                                                 the baseline's stages (no mutation)
  python3 tests/mutations.py remember NAME TEST    record in MUTATE_CACHE that TEST killed NAME
"""
import json
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def entries(path):
    """(line number, fields) of each mutation line: empty lines and '#' comments skipped"""
    with open(path, encoding="utf-8") as f:
        for no, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if line == "" or line.startswith("#"):
                continue
            yield no, line.split("\t")


def check(path):
    bad = 0
    names = {}
    for no, fields in entries(path):
        where = "%s:%d" % (os.path.relpath(path, ROOT), no)
        # four non-empty fields: mutate.sh reads them with IFS=TAB, which folds empty fields away
        if len(fields) != 4 or not all(fields) or " " in fields[3]:
            print("%s: not FILE<TAB>FIND<TAB>REPLACE<TAB>NAME (%d fields, none empty, NAME without spaces)"
                  % (where, len(fields)))
            bad += 1
            continue
        file, find, repl, name = fields
        if name in names:
            print("%s: %s: the name is used on line %d too" % (where, name, names[name]))
            bad += 1
        names[name] = no
        target = os.path.join(ROOT, file)
        if not os.path.isfile(target):
            print("%s: %s: no file %s" % (where, name, file))
            bad += 1
            continue
        n = read(target).count(find)
        if n != 1:
            print("%s: %s: the fixed string occurs %d times in %s, not once" % (where, name, n, file))
            bad += 1
        elif find == repl:
            print("%s: %s: REPLACE is FIND: the mutation changes nothing" % (where, name))
            bad += 1
    print("mutations.py: %d mutations of %s, %d break the rule" % (len(names), os.path.relpath(path, ROOT), bad))
    return 1 if bad else 0


def apply(path, find, repl):
    text = read(path)
    n = text.count(find)
    if n != 1:
        print(n)
        return 3
    with open(path, "w", encoding="utf-8") as f:
        f.write(text.replace(find, repl, 1))
    return 0


def ctest_tests(build):
    """{test: (labels, the executables of BUILD it runs)}: the labels from ctest --show-only=json-v1,
    the commands from BUILD/CTestTestfile.cmake (the JSON leaves out a command whose executable is
    not built yet), kept when they name a target (cmake --build BUILD --target help); mutate.sh
    writes the listing and the targets to BUILD/mutate-tests.json and BUILD/mutate-targets.txt"""
    with open(os.path.join(build, "mutate-tests.json"), encoding="utf-8") as f:
        listing = json.load(f)
    with open(os.path.join(build, "mutate-targets.txt"), encoding="utf-8") as f:
        targets = set(line[4:].split()[0] for line in f if line.startswith("... "))
    commands = {}
    with open(os.path.join(build, "CTestTestfile.cmake"), encoding="utf-8") as f:
        for line in f:
            m = re.match(r"add_test\(\[=\[(.*?)\]=\] (.*)\)$", line.strip())
            if m:
                commands[m.group(1)] = re.findall(r'"((?:[^"\\]|\\.)*)"', m.group(2))
    build = os.path.realpath(build)
    tests = {}
    for t in listing.get("tests", []):
        labels = []
        for prop in t.get("properties", []):
            if prop.get("name") == "LABELS":
                labels = prop.get("value", [])
        runs = [os.path.basename(a) for a in commands.get(t["name"], [])
                if os.path.dirname(os.path.realpath(a)) == build and os.path.basename(a) in targets]
        tests[t["name"]] = (labels, runs)
    return tests


def ctest_seconds(build):
    """each test's seconds in the baseline: ctest's own record (Testing/Temporary/CTestCostData.txt)
    as mutate.sh copied it to BUILD/mutate-seconds.txt after the baseline (ctest's file changes
    with every run: a failed test's figure goes back to its COST); {} before it"""
    seconds = {}
    try:
        with open(os.path.join(build, "mutate-seconds.txt"), encoding="utf-8") as f:
            for line in f:
                fields = line.split()
                if line.startswith("---"):
                    break
                if len(fields) == 3:
                    seconds[fields[0]] = float(fields[2])
    except OSError:
        pass
    return seconds


def cache_file():
    return os.path.join(os.environ.get("MUTATE_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "slewlife-mutate"), "killers")


def killers():
    """{mutation: the test that killed it last time} (only for the order of the run)"""
    found = {}
    try:
        with open(cache_file(), encoding="utf-8") as f:
            for line in f:
                fields = line.rstrip("\n").split("\t")
                if len(fields) == 2:
                    found[fields[0]] = fields[1]
    except OSError:
        pass
    return found


def remember(name, test):
    found = killers()
    found[name] = test
    os.makedirs(os.path.dirname(cache_file()), exist_ok=True)
    with open(cache_file() + ".new", "w", encoding="utf-8") as f:
        for k in sorted(found):
            f.write("%s\t%s\n" % (k, found[k]))
    os.replace(cache_file() + ".new", cache_file())
    return 0


def plan(build, file, name):
    """the stages, each run only when the one before passed, together every test of the labels
    (the verdict "survived" needs them all): (1) the likely killers: the test that killed this
    mutation last time, and the quick unit tests named after the mutated file or its stage
    (src/bearing/ring.c: ring, ringload, bearing); (2) the other quick unit tests (the seconds of
    the baseline, ctest's record); (3) the slower unit tests; (4) the other labels' tests;
    (5) the slow ones (MUTATE_SLOW), without --stop-on-failure"""
    labels = re.compile(os.environ.get("MUTATE_LABELS") or "unit|cases|report|cli")
    first = os.environ.get("MUTATE_FIRST") or "unit"
    slow = re.compile(os.environ.get("MUTATE_SLOW") or r"^(rainflow_ringdown_100k|rainflow_ringdown_1m|numfmt)$")
    tests = ctest_tests(build)
    seconds = ctest_seconds(build)
    chosen = sorted(t for t, (lab, _) in tests.items() if any(labels.search(l) for l in lab))
    is_first = lambda t: first in tests[t][0]
    # quick: under MUTATE_QUICK (0.2) of the longest first-label test's time, a ratio, as the
    # machine's load scales them all (state and raceway_bucket 43 s, ring 5 s idle; 277, 30 busy)
    longest = max([seconds.get(t, 0.0) for t in chosen if is_first(t) and not slow.search(t)] + [0.0])
    quick = float(os.environ.get("MUTATE_QUICK") or 0.2) * longest
    is_quick = lambda t: seconds.get(t, 0.0) <= quick
    stem = os.path.splitext(os.path.basename(file))[0]
    stage = os.path.basename(os.path.dirname(file))
    named = lambda t: t == stage or t.startswith(stem) or stem.startswith(t + "_") or stem == t
    likely = [t for t in chosen if is_first(t) and not slow.search(t) and is_quick(t) and named(t)]
    last = killers().get(name)
    if last in chosen and last not in likely:
        likely.insert(0, last)
    rest = [t for t in chosen if t not in likely]
    stages = [likely,
              [t for t in rest if is_first(t) and not slow.search(t) and is_quick(t)],
              [t for t in rest if is_first(t) and not slow.search(t) and not is_quick(t)],
              [t for t in rest if not is_first(t) and not slow.search(t)],
              [t for t in rest if slow.search(t)]]
    for i, group in enumerate(stages):
        if not group:
            continue
        targets = sorted(set(x for t in group for x in tests[t][1]))
        # a test of a mutation that runs 10 times its stage's longest baseline (at least 60 s)
        # hangs: a failure; none (but the tests' own) where a test has no record (the baseline)
        known = all(t in seconds for t in group)
        timeout = max(60, int(10 * max(seconds.get(t, 0.0) for t in group))) if known else 0
        print("^(%s)$\t%s\t%d\t%d" % ("|".join(group), " ".join(targets) or "-", 0 if i == 4 else 1, timeout))
    return 0


def main(argv):
    if len(argv) >= 1 and argv[0] == "check" and len(argv) <= 2:
        return check(argv[1] if len(argv) == 2 else os.path.join(ROOT, "tests", "mutations.txt"))
    if len(argv) == 4 and argv[0] == "apply":
        return apply(*argv[1:])
    if len(argv) == 4 and argv[0] == "plan":
        return plan(*argv[1:])
    if len(argv) == 3 and argv[0] == "remember":
        return remember(*argv[1:])
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
