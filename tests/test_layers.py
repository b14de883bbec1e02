# SPDX-License-Identifier: Apache-2.0
# test_layers.py ROOT — every #include "X.h" of src/<stage>/*.c|h names a header of its own stage
# or of a stage the stage DEPENDS on in CMakeLists.txt's slewlife_stage(...) (the cli, which
# links the whole library, may include any stage's).  The layer check of the build links each
# stage whole with --no-undefined, which catches an upward call but not an upward use of a
# header alone (a type, a macro, an inline): this test catches those.
# Reference: the DEPENDS lists of CMakeLists.txt, the stages' declared interface.
# And no stage but the analysis reads a candidate's accumulator (sizing_acc.h, sl_sizing_t.acc); the
# presenters (src/present) get the product only, at the type level: no header they include, directly
# or through other headers, is one of the analysis' state headers (the accumulator and the passes'
# streams: STATE_HEADERS), so sl_sizing_t.acc is an incomplete type there and the passes' running
# state unknown; nor does a product header (PRODUCT_HEADERS) include one.  And no function takes
# the case (sl_dutycycle_t, 45 kB), a candidate's sizing or a run by value.
# And one home per fact (issue 29): the check identifiers are defined in analysis/checks.h alone,
# pi, steel's Young's modulus and the turning threshold are written as numbers in base/base.h alone
# (SL_PI, SL_STEEL_YOUNGS_MODULUS, SL_TURNING_RATE).
# And compute once, present many (issue 29): no presenter (src/present) calls the kernel or streams a
# cycle again (PRESENTER_MUST_NOT_CALL: sl_ringload_*, sl_analysis_stream*); the full-rate CSVs are
# written by the sink the analysis pass carries (run_outputs.c sl_run_csv_t).
# Bad input first: the parser is checked on a made-up CMake text and a made-up include.
import os
import re
import shutil
import sys
import tempfile

STAGE = re.compile(r"slewlife_stage\((\w+)(.*?)\)\s*$", re.S | re.M)
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
# a candidate's accumulator (sizing.h sl_sizing_t.acc, sizing_acc.h sl_sizing_acc_t): the analysis' own
WORK = re.compile(r"(?:\.|->)acc->\w+")
# the analysis' state of a candidate and its passes (the accumulator, the streams, the state files)
STATE_HEADERS = ("sizing_acc.h", "sizing_internal.h", "raceway_pass.h", "roller_pass.h", "state.h", "run_state.h")
# what the presenters read of a candidate: its sizing, its ball and its roller raceway's distribution
PRODUCT_HEADERS = ("sizing.h", "raceway_result.h", "roller_result.h")
# a parameter of one of the large records by value (the case is 45 kB): they are passed by pointer
BY_VALUE = re.compile(r"(?:[(,]|^)[ \t]*(?:const[ \t]+)?(sl_dutycycle_t|sl_sizing_t|sl_run_t)[ \t]+\w+[ \t]*(?:\[[^]]*\])?[ \t]*[,)]", re.M)
# what no presenter calls: the kernel, or a cycle's samples streamed again (comments aside)
PRESENTER_MUST_NOT_CALL = re.compile(r"\b(sl_ringload_\w+|sl_analysis_stream\w*)\s*\(")
COMMENT = re.compile(r"/\*.*?\*/|//[^\n]*", re.S)
# one home per fact: (what, the pattern of a second home, the one file that may hold it)
ONE_HOME = (
    ("a check identifier", re.compile(r"#\s*define\s+SL_CHECK_\w+\s"), os.path.join("analysis", "checks.h")),
    ("pi", re.compile(r"\b3\.14159|\b6\.283[0-9]|#\s*define\s+\w*PI\b"), os.path.join("base", "base.h")),
    ("steel's Young's modulus", re.compile(r"\b20[78](?:\.0*)?e9\b|\b20[78](?:\.0*)?e3\b|\b2\.0[78]e11\b"),
     os.path.join("base", "base.h")),
    # the turning threshold: a slew rate (qd1, omega, w, rate, speed) compared with 1e-6 rad/s
    ("the turning threshold",
     re.compile(r"#\s*define\s+\w*TURNING\w*\s|fabs\(\s*(?:qd\w*|omega\w*|w|rate\w*|speed\w*)\s*\)\s*[<>]=?\s*1e-0?6\b"),
     os.path.join("base", "base.h")),
)


def stages_of(cmake):
    """stage -> the set of stages it DEPENDS on (slewlife_NAME entries; others are system libraries)"""
    deps = {}
    for m in STAGE.finditer(cmake):
        body = m.group(2)
        if "DEPENDS" not in body:
            raise ValueError("slewlife_stage(%s) without DEPENDS" % m.group(1))
        after = body.split("DEPENDS", 1)[1]
        deps[m.group(1)] = set(re.findall(r"\bslewlife_(\w+)", after))
    return deps


def violations(src, deps):
    """(file, header, header's stage) of every include a stage may not use"""
    home = {}  # header name -> its stage folder
    for stage in os.listdir(src):
        folder = os.path.join(src, stage)
        if os.path.isdir(folder):
            for f in os.listdir(folder):
                if f.endswith(".h"):
                    if f in home:
                        raise ValueError("header %s in two stages: %s and %s" % (f, home[f], stage))
                    home[f] = stage
    bad = []
    for stage in sorted(os.listdir(src)):
        folder = os.path.join(src, stage)
        if not os.path.isdir(folder) or stage == "cli":
            continue
        if stage not in deps:
            bad.append((folder, "(folder)", "no slewlife_stage(%s) in CMakeLists.txt" % stage))
            continue
        allowed = deps[stage] | {stage}
        for f in sorted(os.listdir(folder)):
            if not (f.endswith(".c") or f.endswith(".h")):
                continue
            with open(os.path.join(folder, f), encoding="utf-8") as fp:
                text = fp.read()
            for h in INCLUDE.findall(text):
                owner = home.get(os.path.basename(h))
                if owner is not None and owner not in allowed:
                    bad.append((os.path.join(stage, f), h, owner))
    return bad


def headers_of(src):
    """header name -> its path under src"""
    home = {}
    for stage in os.listdir(src):
        folder = os.path.join(src, stage)
        if os.path.isdir(folder):
            for f in os.listdir(folder):
                if f.endswith(".h"):
                    home[f] = os.path.join(folder, f)
    return home


def closure(path, home, seen):
    """the headers of src that path includes, directly or through other headers (into seen)"""
    with open(path, encoding="utf-8") as fp:
        text = fp.read()
    for h in INCLUDE.findall(text):
        h = os.path.basename(h)
        if h in home and h not in seen:
            seen.add(h)
            closure(home[h], home, seen)
    return seen


def state_reach(src):
    """(file, state header) of every presenter (src/present) and product header that includes one of
    STATE_HEADERS, directly or through other headers"""
    home = headers_of(src)
    files = [home[h] for h in PRODUCT_HEADERS if h in home]
    folder = os.path.join(src, "present")
    if os.path.isdir(folder):
        files += [os.path.join(folder, f) for f in sorted(os.listdir(folder)) if f.endswith((".c", ".h"))]
    bad = []
    for path in files:
        reached = closure(path, home, set())
        bad += [(os.path.relpath(path, src), h) for h in STATE_HEADERS if h in reached]
    return bad


def work_readers(src):
    """(file, use) of every read of a candidate's accumulator (sl_sizing_acc_t) outside src/analysis: the
    presenters, the study and the cli read the product only (sizing.h)"""
    bad = []
    for stage in sorted(os.listdir(src)):
        folder = os.path.join(src, stage)
        if not os.path.isdir(folder) or stage == "analysis":
            continue
        for f in sorted(os.listdir(folder)):
            if f.endswith(".c") or f.endswith(".h"):
                with open(os.path.join(folder, f), encoding="utf-8") as fp:
                    bad += [(os.path.join(stage, f), use) for use in WORK.findall(fp.read())]
    return bad


def by_value(src):
    """(file, type) of every parameter that passes the case, a candidate's sizing or a run by value"""
    bad = []
    for stage in sorted(os.listdir(src)):
        folder = os.path.join(src, stage)
        if not os.path.isdir(folder):
            continue
        for f in sorted(os.listdir(folder)):
            if f.endswith(".c") or f.endswith(".h"):
                with open(os.path.join(folder, f), encoding="utf-8") as fp:
                    bad += [(os.path.join(stage, f), ty) for ty in BY_VALUE.findall(fp.read())]
    return bad


def second_homes(src):
    """(file, what) of every fact written outside its one home (ONE_HOME)"""
    bad = []
    for stage in sorted(os.listdir(src)):
        folder = os.path.join(src, stage)
        if not os.path.isdir(folder):
            continue
        for f in sorted(os.listdir(folder)):
            if f.endswith(".c") or f.endswith(".h"):
                name = os.path.join(stage, f)
                with open(os.path.join(folder, f), encoding="utf-8") as fp:
                    text = fp.read()
                bad += [(name, what) for what, pattern, home in ONE_HOME if name != home and pattern.search(text)]
    return bad


def presenter_calls(src):
    """(file, function) of every call of the kernel or of a cycle's stream by a presenter (src/present)"""
    folder = os.path.join(src, "present")
    bad = []
    for f in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
        if f.endswith(".c") or f.endswith(".h"):
            with open(os.path.join(folder, f), encoding="utf-8") as fp:
                code = COMMENT.sub(" ", fp.read())
            bad += [(os.path.join("present", f), name) for name in PRESENTER_MUST_NOT_CALL.findall(code)]
    return bad


def self_test(tmp):
    """the checker on made-up input: a missing DEPENDS is refused, an upward include is found"""
    try:
        stages_of("slewlife_stage(a SOURCES a.c)\n")
        return "a stage without DEPENDS was accepted"
    except ValueError:
        pass
    deps = stages_of("slewlife_stage(low SOURCES low.c DEPENDS m)\n"
                     "slewlife_stage(high SOURCES high.c DEPENDS slewlife_low m)\n")
    if deps != {"low": set(), "high": {"low"}}:
        return "DEPENDS parsed as %r" % deps
    for stage, name, text in (("low", "low.h", '#include "high.h"\n'), ("high", "high.h", '#include "low.h"\n')):
        os.makedirs(os.path.join(tmp, stage), exist_ok=True)
        with open(os.path.join(tmp, stage, name), "w", encoding="utf-8") as fp:
            fp.write(text)
    bad = violations(tmp, deps)
    if bad != [(os.path.join("low", "low.h"), "high.h", "high")]:
        return "the upward include of the made-up tree: found %r" % bad
    os.makedirs(os.path.join(tmp, "analysis"), exist_ok=True)
    with open(os.path.join(tmp, "analysis", "a.c"), "w", encoding="utf-8") as fp:
        fp.write("s->acc->study = 1;\n")
    with open(os.path.join(tmp, "high", "p.c"), "w", encoding="utf-8") as fp:
        fp.write("if (s->acc->raceway_deferred || r.acc->may_pass || s->worker.x) {}\n")
    found = work_readers(tmp)
    want = [(os.path.join("high", "p.c"), "->acc->raceway_deferred"), (os.path.join("high", "p.c"), ".acc->may_pass")]
    if found != want:
        return "the accumulator reads of the made-up tree: found %r" % found
    os.makedirs(os.path.join(tmp, "present"), exist_ok=True)
    os.makedirs(os.path.join(tmp, "analysis"), exist_ok=True)
    for stage, name, text in (("present", "page.c", '#include "sizing.h"\n'), ("present", "table.c", '#include "mid.h"\n'),
                              ("analysis", "sizing.h", "struct sl_sizing_acc;\n"), ("analysis", "mid.h", '#include "raceway_pass.h"\n'),
                              ("analysis", "raceway_pass.h", '#include "sizing_acc.h"\n'), ("analysis", "sizing_acc.h", "\n")):
        with open(os.path.join(tmp, stage, name), "w", encoding="utf-8") as fp:
            fp.write(text)
    found = state_reach(tmp)
    want = [(os.path.join("present", "table.c"), "sizing_acc.h"), (os.path.join("present", "table.c"), "raceway_pass.h")]
    if found != want:
        return "the state headers a presenter reaches in the made-up tree: found %r" % found
    with open(os.path.join(tmp, "high", "v.c"), "w", encoding="utf-8") as fp:
        fp.write("int f(const sl_dutycycle_t *dc, int k);\nint g(int k,\n           const sl_sizing_t s);\n"
                 "void h(sl_run_t run) { sl_dutycycle_t copy = *dc; sl_sizing_t s[2]; }\n")
    found = [x for x in by_value(tmp) if x[0].endswith("v.c")]
    if found != [(os.path.join("high", "v.c"), "sl_sizing_t"), (os.path.join("high", "v.c"), "sl_run_t")]:
        return "the parameters by value of the made-up tree: found %r" % found
    with open(os.path.join(tmp, "high", "h.c"), "w", encoding="utf-8") as fp:
        fp.write('#define SL_CHECK_X "x"\nstatic const double e = 208e9, w = 6.2832;\nif (fabs(qd1) > 1e-6) {}\n')
    found = second_homes(tmp)
    want = [(os.path.join("high", "h.c"), w) for w in ("a check identifier", "pi", "steel's Young's modulus",
                                                        "the turning threshold")]
    if found != want:
        return "the second homes of the made-up tree: found %r" % found
    with open(os.path.join(tmp, "present", "csv.c"), "w", encoding="utf-8") as fp:
        fp.write("/* not sl_ringload_run(w) */ int f(const sl_ringload_sample_t *x) {\n"
                 "  st = sl_analysis_stream (dc, c, row, w, d); w = sl_ringload_new(&mc, d); }\n")
    found = presenter_calls(tmp)
    if found != [(os.path.join("present", "csv.c"), "sl_analysis_stream"), (os.path.join("present", "csv.c"), "sl_ringload_new")]:
        return "the presenters' calls of the kernel in the made-up tree: found %r" % found
    return None


def main():
    root = sys.argv[1]
    tmp = tempfile.mkdtemp(prefix="slewlife-layers-")
    try:
        fail = self_test(tmp)
    finally:
        shutil.rmtree(tmp)
    if fail:
        print("not ok - the checker itself: " + fail)
        return 1
    print("ok - the checker finds an upward include in a made-up tree")
    with open(os.path.join(root, "CMakeLists.txt"), encoding="utf-8") as fp:
        deps = stages_of(fp.read())
    bad = violations(os.path.join(root, "src"), deps)
    for f, h, owner in bad:
        print("not ok - src/%s includes %s of stage %s, not among its DEPENDS" % (f, h, owner))
    if not bad:
        print("ok - every include of src/ within its stage's DEPENDS (%d stages)" % len(deps))
    readers = work_readers(os.path.join(root, "src"))
    for f, use in readers:
        print("not ok - src/%s reads a candidate's accumulator (%s): outside src/analysis only the product" % (f, use))
    if not readers:
        print("ok - no stage but the analysis reads a candidate's accumulator (sizing_acc.h sl_sizing_acc_t)")
    reach = state_reach(os.path.join(root, "src"))
    for f, h in reach:
        print("not ok - src/%s includes the analysis' state header %s: presenters and product headers see the "
              "product only" % (f, h))
    if not reach:
        print("ok - no presenter and no product header includes a state header (%s)" % ", ".join(STATE_HEADERS))
    copies = by_value(os.path.join(root, "src"))
    for f, ty in copies:
        print("not ok - src/%s takes a %s by value: pass a pointer (const unless the callee changes it)" % (f, ty))
    if not copies:
        print("ok - no function of src/ takes the case, a sizing or a run by value")
    homes = second_homes(os.path.join(root, "src"))
    for f, what in homes:
        print("not ok - src/%s writes %s outside its one home (test_layers.py ONE_HOME)" % (f, what))
    if not homes:
        print("ok - check identifiers, pi, steel's Young's modulus and the turning threshold each in one home")
    calls = presenter_calls(os.path.join(root, "src"))
    for f, name in calls:
        print("not ok - src/%s calls %s: a presenter reads the analysis' result, it runs no kernel and streams "
              "no cycle again (the full-rate CSVs: the pass's sink, run_outputs.c)" % (f, name))
    if not calls:
        print("ok - no presenter calls the kernel or streams a cycle again (sl_ringload_*, sl_analysis_stream*)")
    return 1 if bad or readers or copies or reach or homes or calls else 0


if __name__ == "__main__":
    sys.exit(main())
