#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""manpages.py — generate the reference man pages from what the program reads and writes
(Python 3, stdlib only), so that they cannot drift:

  python3 src/cli/manpages.py case [--update]              slewlife-case(5): the prose of
        src/cli/slewlife-case.5.md and every element and attribute of standards/dutycycle.xsd
        (unit, default, meaning from its xs:documentation)
  python3 src/cli/manpages.py results SLEWLIFE [--update]  slewlife-results(5): the prose of
        src/cli/slewlife-results.5.md, every key of standards/results.schema.json and every
        CSV file with its columns, as the program SLEWLIFE writes them for the shipped cases

  python3 src/cli/manpages.py cmd SLEWLIFE [--update]      slewlife(1): the prose of
        src/cli/slewlife.1.md, its SYNOPSIS and every command's options from the option
        tables of the program SLEWLIFE (src/cli/*.c), read through its --help

Without --update the page is generated and compared with the checked-in src/cli/slewlife-*.5:
exit 1 and a diff when they differ (ctest readme_reference and docs_man).  The prose files are
a small Markdown subset: "# SECTION", "## Subsection", paragraphs, "* " items (continued by
indented lines), ``` blocks, "| a | b |" tables (a tagged paragraph a row), `code`, **bold**,
*italic*, "### TAG" a tagged paragraph (the paragraphs up to the next heading are its body),
and "@@NAME@@" or "@@NAME ARG@@" on a line of its own where a generated part goes; the "* `--opt`:
..." items right after "@@OPTIONS CMD@@" add to the help of those options of CMD ("* `--opt`
instead: ..." replaces it).
"""
import difflib
import json
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
XSD = os.path.join(ROOT, "standards", "dutycycle.xsd")
RESULTS_SCHEMA = os.path.join(ROOT, "standards", "results.schema.json")
XS = "{http://www.w3.org/2001/XMLSchema}"
DATE = "2026-12-15"
VERSION = "slewlife 0.1.0"


# ---- roff ---------------------------------------------------------------------------------
def esc(text, code=False):
    """plain text to roff: backslashes, non-ASCII as \\[uXXXX], hyphens in code as \\-"""
    out = ["\\%"] if code else []
    for ch in text:
        if ch == "\\":
            out.append("\\e")
        elif ch == "-" and code:
            out.append("\\-")
        elif ord(ch) > 127:
            out.append("\\[u%04X]" % ord(ch))
        else:
            out.append(ch)
    return "".join(out)


def inline(text):
    """`code`, **bold**, *italic* and \\* (a literal star) to roff"""
    out, i = [], 0
    pat = re.compile(r"`([^`]+)`|\*\*(.+?)\*\*|(?<![\w\\])\*(?!\s)(.+?)(?<![\s\\])\*(?!\w)|\\\*")
    for m in pat.finditer(text):
        out.append(esc(text[i:m.start()]))
        if m.group(1) is not None:
            code = esc(m.group(1), code=True)
            done = "".join(out)
            k = max(done.rfind(" "), done.rfind("\n")) + 1
            if k < len(done):  # inside a word, "(`x`": \% before the word (no hyphenation), not in it (a hyphen)
                done = done if "\\%" in done[k:] else done[:k] + "\\%" + done[k:]
                code = code[2:]
            out = [done, "\\fB" + code + "\\fR"]
        elif m.group(2) is not None:
            out.append("\\fB" + inline(m.group(2)) + "\\fR")
        elif m.group(3) is not None:
            out.append("\\fI" + inline(m.group(3)) + "\\fR")
        else:
            out.append("*")
        i = m.end()
    out.append(esc(text[i:]))
    return "".join(out)


def lines_of(text):
    """roff text lines: none may start with a control character"""
    return ["\\&" + l if l[:1] in (".", "'") else l for l in text.split("\n")]


def fill(words):
    """a paragraph's roff text, one line a sentence-ish (roff fills it anyway)"""
    return "\n".join(lines_of(inline(" ".join(w.strip() for w in words))))


INSTEAD = object()  # a note that takes the place of the help's words ("this text" reads wrong on a page)


def notes_after(src, i):
    """the "* `--opt`: text" items from line i on: ({opt: [lines]}, the line after them); "* `--opt`
    instead: text" stands in place of the option's help"""
    notes, name = {}, None
    while i < len(src):
        line = src[i]
        m = re.match(r"\* `(--[a-z][a-z-]*)`( instead)?: (.*)$", line)
        if m:
            if m.group(1) in notes:
                raise SystemExit("manpages.py: two notes on %s" % m.group(1))
            name = m.group(1)
            notes[name] = [INSTEAD] * bool(m.group(2)) + [m.group(3)]
        elif name and line.startswith("  ") and line.strip():
            notes[name].append(line)
        elif line.strip():
            break
        i += 1
    return notes, i


def markdown(text, parts):
    """the Markdown subset to roff; parts: NAME -> generated roff, or a function of the notes
    that follow its marker"""
    out, para, item = [], [], None
    tagged = 0  # 1: under a ### tag, its first paragraph next; 2: its further paragraphs
    src = text.split("\n")

    def flush():
        nonlocal para, item, tagged
        if item is not None:
            out.append(".IP \\(bu 2\n" + fill(item))
            item = None
        elif para and tagged:
            out.append((".IP\n" if tagged == 2 else "") + fill(para))
            tagged = 2
        elif para:
            out.append(".PP\n" + fill(para))
        para = []

    i = 0
    while i < len(src):
        line = src[i]
        if line.startswith("```"):
            flush()
            j = i + 1
            block = []
            while not src[j].startswith("```"):
                block.append(esc(src[j]))
                j += 1
            out.append((".IP\n" if tagged else ".PP\n") + ".EX\n" + "\n".join(lines_of("\n".join(block))) + "\n.EE")
            i = j + 1
            continue
        m = re.match(r"@@(\w+(?: [\w-]+)?)@@$", line.strip())
        if re.match(r"<!--.*-->$", line.strip()):
            flush()  # a comment: the SPDX line
        elif m:
            flush()
            tagged = 0
            part = parts[m.group(1)]
            if callable(part):
                notes, i = notes_after(src, i + 1)
                out.append(part(notes).rstrip("\n"))
                continue
            out.append(part.rstrip("\n"))
        elif line.startswith("### "):
            flush()
            tagged = 1
            out.append(".TP\n" + fill([line[4:].strip()]))
        elif line.startswith("## "):
            flush()
            tagged = 0
            out.append(".SS " + esc(line[3:].strip()))
        elif line.startswith("# "):
            flush()
            tagged = 0
            out.append(".SH " + esc(line[2:].strip()))
        elif line.startswith("|"):
            flush()
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if not all(re.match(r"^-+$", c) for c in cells):
                out.append(".TP\n" + fill([cells[0]]) + "\n" + fill([" \u2014 ".join(cells[1:])]))
        elif line.startswith("* "):
            flush()
            item = [line[2:]]
        elif item is not None and line.startswith("  ") and line.strip():
            item.append(line)
        elif not line.strip():
            flush()
        else:
            if item is not None:
                flush()
            para.append(line)
        i += 1
    flush()
    return "\n".join(out) + "\n"


def page(name, section, title, summary, source, parts):
    md = open(os.path.join(HERE, source), encoding="utf-8").read()
    head = (".\\\" SPDX-License-Identifier: Apache-2.0\n"
            ".\\\" %s(%s), generated by src/cli/manpages.py from src/cli/%s and the sources it names:\n"
            ".\\\" do not edit by hand; run the generator with --update instead.\n"
            ".TH %s %s %s \"%s\" \"%s\"\n" % (name, section, source, name.upper(), section, DATE,
                                              VERSION, title))
    head += ".nh\n.ad l\n.SH NAME\n%s \\- %s\n" % (name.replace("-", "\\-"), esc(summary))
    return head + markdown(md, parts)


# ---- slewlife-case(5): the schema ------------------------------------------------------------
def local(qname):
    return qname.split(":", 1)[1] if qname and ":" in qname else qname


class Schema:
    """every element and attribute of the duty-cycle schema, in document order"""

    def __init__(self, path):
        self.root = ET.parse(path).getroot()
        self.complex = {e.get("name"): e for e in self.root.findall(XS + "complexType")}
        self.simple = {e.get("name"): e for e in self.root.findall(XS + "simpleType")}
        self.groups = {e.get("name"): e for e in self.root.findall(XS + "group")}
        self.rows = []
        self.seen_type = {}
        self.seen_group = {}

    @staticmethod
    def doc(node):
        d = node.find(XS + "annotation/" + XS + "documentation")
        unit = default = None
        text = []
        if d is None:
            return unit, default, ""
        for line in "".join(d.itertext()).split("\n"):
            line = line.strip()
            if line.startswith("unit:") and not text:
                unit = line[5:].strip()
            elif line.startswith("default:") and not text:
                default = line[8:].strip()
            elif line:
                text.append(line)
        return unit, default, " ".join(text)

    def describe(self, qname):
        name = local(qname)
        if qname and qname.startswith("xs:"):
            return {"double": "a number", "positiveInteger": "an integer >= 1",
                    "boolean": "true or false", "string": "text"}.get(name, name)
        st = self.simple.get(name)
        if st is None:
            return name
        r = st.find(XS + "restriction")
        if st.find(XS + "list") is not None:
            return "numbers"
        if r is None:
            return name
        enums = [e.get("value") for e in r.findall(XS + "enumeration")]
        if enums:
            return "one of " + ", ".join("`%s`" % v for v in enums)
        base = self.describe(r.get("base"))
        for facet, words in (("length", "exactly %s"), ("maxLength", "at most %s"), ("minLength", "at least %s")):
            f = r.find(XS + facet)
            if f is not None and base == "numbers":
                base = "numbers, " + words % f.get("value")
        if r.find(XS + "pattern") is not None:
            base = "a name (letters, digits, `_ . -`, 1 to 63 characters)"
        return base

    def row(self, name, occurs, unit, default, meaning):
        self.rows.append((name, occurs, unit or "\u2014", default or "\u2014", meaning))

    def attributes(self, ctype):
        out = list(ctype.findall(XS + "attribute"))
        ext = ctype.find(XS + "simpleContent/" + XS + "extension")
        if ext is not None:
            base = self.complex.get(local(ext.get("base")))
            if base is not None:
                out = self.attributes(base) + out
            out += ext.findall(XS + "attribute")
        return out

    def text_content(self, ctype, simple_name):
        if simple_name:
            return self.describe(simple_name)
        if ctype is None:
            return None
        ext = ctype.find(XS + "simpleContent/" + XS + "extension")
        if ext is None:
            return None
        base = local(ext.get("base"))
        if base in self.complex:
            return self.text_content(self.complex[base], None)
        return self.describe(ext.get("base"))

    def element(self, el, path, choice=False):
        ctype = el.find(XS + "complexType")
        tname = local(el.get("type"))
        simple_name = None
        if ctype is None and tname in self.complex:
            ctype = self.complex[tname]
        elif ctype is None:
            simple_name = el.get("type")
        lo, hi = el.get("minOccurs", "1"), el.get("maxOccurs", "1")
        occurs = lo if lo == hi else "%s..%s" % (lo, hi)
        if choice:
            occurs, lo = "one of", "0"
        unit, default, meaning = self.doc(el)
        text = self.text_content(ctype, simple_name)
        if text:
            meaning += " Text: %s." % text
        if tname in self.seen_type:
            self.row(path, occurs, unit, default or ("required" if lo != "0" else None),
                     meaning + " Attributes and content as for `%s`." % self.seen_type[tname])
            return
        if tname:
            self.seen_type[tname] = path
        self.row(path, occurs, unit, default or ("required" if lo != "0" else None), meaning)
        if ctype is None:
            return
        for a in self.attributes(ctype):
            au, ad, am = self.doc(a)
            values = self.describe(a.get("type"))
            if values.startswith("one of") or values in ("true or false", "an integer >= 1"):
                am += " Values: %s." % values
            self.row("%s@%s" % (path, a.get("name")), "", au,
                     ad or ("required" if a.get("use") == "required" else None), am)
        self.children(ctype, path)

    def children(self, node, path, choice=False):
        for c in node:
            if c.tag == XS + "element":
                self.element(c, (path + "/" if path else "") + c.get("name"), choice)
            elif c.tag in (XS + "sequence", XS + "choice"):
                self.children(c, path, c.tag == XS + "choice")
            elif c.tag == XS + "group":
                g = local(c.get("ref"))
                if g in self.seen_group:
                    k = max(i for i, r in enumerate(self.rows) if r[0] == path)
                    self.rows[k] = self.rows[k][:4] + (self.rows[k][4] + " Its law (one child): as for `%s`."
                                                       % self.seen_group[g],)
                else:
                    self.seen_group[g] = path
                    self.children(self.groups[g], path)

    def walk(self):
        for el in self.root.findall(XS + "element"):
            name = el.get("name")
            ctype = el.find(XS + "complexType")
            unit, default, meaning = self.doc(el)
            self.row(name, "1", unit, default, meaning)
            for a in ctype.findall(XS + "attribute"):
                au, ad, am = self.doc(a)
                self.row("%s@%s" % (name, a.get("name")), "", au,
                         ad or ("required" if a.get("use") == "required" else None), am)
            self.children(ctype, "" if name == "dutycycle" else name)
        return self.rows

    def roff(self):
        out = []
        for name, occurs, unit, default, meaning in self.walk():
            facts = []
            if occurs:
                facts.append("occurs " + occurs)
            facts.append("unit " + unit)
            facts.append("default " + default)
            out.append(".TP\n.B %s\n%s\n.br\n%s" % (esc(name, True), fill(["(" + "; ".join(facts) + ")"]),
                                                    fill([meaning])))
        return "\n".join(out) + "\n"


def case_page():
    return page("slewlife-case", "5", "File Formats",
                "the duty-cycle file of slewlife: the machine, its working cycles, the candidate bearings, "
                "the lubricant and the duty", "slewlife-case.5.md", {"ELEMENTS": Schema(XSD).roff()})


# ---- slewlife-results(5): the JSON Schema and the CSV files ------------------------------------
class ResultsSchema:
    def __init__(self, path):
        self.root = json.load(open(path, encoding="utf-8"))
        self.defs = self.root["$defs"]
        self.rows = []
        self.seen = {}

    def quantity(self, name):
        """the unit of a quantity definition q_UNIT / qn_UNIT, or None"""
        d = self.defs.get(name, {})
        unit = d.get("properties", {}).get("unit", {}).get("const")
        if re.match(r"qn?_", name) and unit is not None:
            return unit, name.startswith("qn_")
        return None

    def kind(self, node):
        """(words for the value, the node to expand or None, the definition's name or None)"""
        if "$ref" in node:
            name = node["$ref"].split("/")[-1]
            q = self.quantity(name)
            if q:
                return ("a quantity in %s (`value`, `unit`)%s" % (q[0], ", value null: none" if q[1] else "")), None, None
            d = self.defs[name]
            words, sub, _ = self.kind(d)
            return words, sub, name
        if "oneOf" in node or "anyOf" in node:
            alts = node.get("oneOf") or node.get("anyOf")
            nonnull = [a for a in alts if a.get("type") != "null"]
            words, sub, ref = self.kind(nonnull[0]) if len(nonnull) == 1 else ("one of several forms", None, None)
            if len(nonnull) < len(alts):
                words += ", or null"
            return words, sub, ref
        if "const" in node:
            return "always `%s`" % json.dumps(node["const"]), None, None
        if "enum" in node:
            return "one of " + ", ".join("`%s`" % json.dumps(v) for v in node["enum"]), None, None
        t = node.get("type")
        if isinstance(t, list):
            t = " or ".join(t)
        if t == "array":
            words, sub, ref = self.kind(node.get("items", {}))
            return "an array, each item " + words, sub, ref
        if t == "object" and "properties" in node:
            return "an object", node, None
        return {"string": "text", "integer": "an integer", "number": "a number", "boolean": "true or false",
                "object": "an object", "null": "null"}.get(t, t or "any value"), None, None

    def walk(self, node, path):
        required = set(node.get("required", []))
        for key, sub in node.get("properties", {}).items():
            p = path + "." + key if path else key
            words, expand, ref = self.kind(sub)
            desc = sub.get("description") or (self.defs[ref].get("description") if ref else None) or ""
            if not sub.get("description") and ref and self.quantity(ref):
                desc = ""
            if ref and ref in self.seen and expand is not None:
                words += "; keys as for `%s`" % self.seen[ref]
                expand = None
            elif ref and expand is not None:
                self.seen[ref] = p + ("[]" if words.startswith("an array") else "")
            opt = "" if key in required else " (optional)"
            self.rows.append((p, words + opt, desc))
            if expand is not None:
                self.walk(expand, p + ("[]" if words.startswith("an array") else ""))

    def roff(self):
        self.walk(self.root, "")
        out = []
        for p, words, desc in self.rows:
            out.append(".TP\n.B %s\n%s" % (esc(p, True), fill([words[0].upper() + words[1:] + "." +
                                                                (" " + desc[0].upper() + desc[1:].rstrip(".") + "." if desc else "")])))
        return "\n".join(out) + "\n"


# what each CSV file is; the columns come from the files the program writes
CSV_FILES = [
    ("run", "BASE-CYCLE-loads.csv", "The ring-load history of one cycle, one row a sample (also `slewlife loads`)."),
    ("run", "BASE-CYCLE-drives.csv", "The drive torques of one cycle, one row a sample."),
    ("run", "BASE-CYCLE-cylinders.csv", "With `<cylinder>`s: each cylinder's length, force and both pressures, one "
                                        "row a sample (columns named by the cylinders)."),
    ("run", "BASE-peaks.csv", "Extremes of every signal of every cycle, with their times."),
    ("run", "BASE-checks.csv", "Every check of every candidate, of the structure and of the cylinders."),
    ("run", "BASE-candidates.csv", "One row a candidate bearing: ratings, static safety, equivalent load, lives."),
    ("run", "BASE-spectrum.csv", "The rainflow matrix of the tilting moment M of every cycle (20 x 20 classes)."),
    ("run", "BASE-collective.csv", "With a duty: the load collective for the bearing maker (ten levels of M, the "
                                   "idle time, the spectra's rows and the load cases)."),
    ("run", "BASE-torque.csv", "With a `<gear>`: the slew drive's torque collective of every candidate."),
    ("run", "BASE-cylinders.csv", "With `<cylinder>`s: each cylinder's peaks and its pressure check."),
    ("run", "BASE-lubrication.csv", "With a lubricant: the film of every candidate over every cycle."),
    ("run", "BASE-lubrication-curves.csv", "With a lubricant: the curves of the lubrication page (viscosity "
                                           "against temperature, a_ISO against kappa)."),
    ("rainflow", "CYCLES.csv", "`slewlife rainflow`: the cycles in the order they close, the residue last."),
    ("sweep", "BASE-sweep.csv", "`slewlife sweep`: one row a variant.  The parameters' columns are named "
                                "ELEMENT_ATTRIBUTE_UNIT (payload_mass_kg; `BASE-sweep-parameters.csv` "
                                "gives each one's XPath); ID_value and ID_utilisation follow for every check of the "
                                "shown candidate, of the structure and of the cylinders (here those of "
                                "cases/excavator-working-cycle.xml); with a roller `<raceway>` candidate "
                                "the shown candidate's roller rows N at its governing point (N = 1 the "
                                "crossed or the main axial row, 2 the retaining, 3 the radial row; empty "
                                "for a row it has not) before error: the largest slice line load (N/m), "
                                "the largest slice pressure (Pa), the load safety fs (p_lim / p_max)^2 "
                                "and the row's slice life over the duty, its raceways in series (s) (here "
                                "those of cases/excavator-40t-roller.xml)."),
    ("sweep", "BASE-sweep-parameters.csv", "`slewlife sweep`: one row a parameter: its column in "
                                           "`BASE-sweep.csv`, its unit, its XPath, the number of nodes it "
                                           "selects and the case's value."),
    ("sweep", "BASE-tornado.csv", "`slewlife sweep --tornado`: one row a parameter."),
    ("sweep", "BASE-mc.csv", "`slewlife sweep --mc`: the Monte Carlo summary of the case's own bearing."),
    ("envelope", "BASE-envelope.csv", "`slewlife envelope`: one row a pose and state (the joint columns are named "
                                      "by the bodies, here those of tests/hydraulics-case.xml)."),
]


def compress(columns):
    """q1_rad,q2_rad,q3_rad,q4_rad -> q1_rad .. q4_rad"""
    out, i = [], 0
    while i < len(columns):
        m = re.match(r"^([A-Za-z]+)(\d+)(_.*)?$", columns[i])
        j = i
        if m:
            while j + 1 < len(columns):
                n = re.match(r"^([A-Za-z]+)(\d+)(_.*)?$", columns[j + 1])
                if not n or n.group(1) != m.group(1) or n.group(3) != m.group(3) or int(n.group(2)) != int(m.group(2)) + (j + 1 - i):
                    break
                j += 1
        if j - i >= 2:
            out.append(columns[i] + " .. " + columns[j])
        else:
            out.extend(columns[i:j + 1])
        i = j + 1
    return out


def csv_headers(slewlife):
    """the header of every CSV file the program writes for the shipped cases"""
    tmp = tempfile.mkdtemp()
    wc = os.path.join(ROOT, "cases", "excavator-working-cycle.xml")
    hy = os.path.join(ROOT, "tests", "hydraulics-case.xml")
    mk = os.path.join(ROOT, "cases", "excavator-22t-maker.xml")
    rl = os.path.join(ROOT, "cases", "excavator-40t-roller.xml")
    cmds = [[slewlife, "run", "-q", wc, "-o", tmp + "/wc.pdf"],
            [slewlife, "run", "-q", hy, "-o", tmp + "/hy.pdf"],
            [slewlife, "run", "-q", mk, "-o", tmp + "/mk.pdf"],
            [slewlife, "rainflow", "-q", tmp + "/wc-truck-loading-loads.csv", "--column", "M", "-o", tmp + "/rf.csv"],
            [slewlife, "sweep", "-q", wc, "-j", "1", "-o", tmp + "/g", "--vary", "/dutycycle/machine/payload/@mass=400,900"],
            [slewlife, "sweep", "-q", rl, "-j", "1", "-o", tmp + "/rl", "--vary", "/dutycycle/machine/payload/@mass=3600"],
            [slewlife, "sweep", "-q", wc, "-j", "1", "-o", tmp + "/t", "--tornado", "/dutycycle/machine/payload/@mass=20"],
            [slewlife, "sweep", "-q", wc, "-j", "1", "-o", tmp + "/m", "--mc", "3", "--seed", "1",
             "--dist", "/dutycycle/machine/payload/@mass=normal:900:150"],
            [slewlife, "envelope", "-q", hy, "-o", tmp + "/e", "--joint", "boom=-0.8:0.9:2", "--joint", "stick=0:1:2"]]
    for c in cmds:
        r = subprocess.run(c, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, cwd=tmp)
        if r.returncode not in (0, 1):
            sys.stderr.write(r.stderr.decode())
            raise SystemExit("manpages.py: %s failed (exit %d)" % (" ".join(c), r.returncode))
    files = {}
    for f in os.listdir(tmp):
        if f.endswith(".csv"):
            files[f] = open(os.path.join(tmp, f), encoding="utf-8").readline().strip().split(",")
    dist = subprocess.run([slewlife, "distribution", "-q", wc, "--load", "200e3,20e3,400e3"], cwd=tmp,
                          stdout=subprocess.PIPE, stderr=subprocess.DEVNULL).stdout
    for f in os.listdir(tmp):
        os.remove(os.path.join(tmp, f))
    os.rmdir(tmp)
    return files, json.loads(dist)


def csv_roff(files):
    names = {"BASE-CYCLE-loads.csv": "wc-truck-loading-loads.csv", "BASE-CYCLE-drives.csv": "wc-truck-loading-drives.csv",
             "BASE-CYCLE-cylinders.csv": "hy-truck-loading-cylinders.csv", "CYCLES.csv": "rf.csv",
             "BASE-sweep.csv": "g-sweep.csv", "BASE-sweep-parameters.csv": "g-sweep-parameters.csv", "BASE-tornado.csv": "t-tornado.csv", "BASE-mc.csv": "m-mc.csv",
             "BASE-envelope.csv": "e-envelope.csv"}
    known = set()
    out = []
    for _, name, what in CSV_FILES:
        f = names.get(name) or "mk-" + name[5:]
        if f not in files:
            f = "hy-" + name[5:]
        if f not in files:
            raise SystemExit("manpages.py: the program wrote no %s for the cases tried" % name)
        known.add(f)
        cols = compress(files[f])
        if name == "BASE-sweep.csv":
            checks = [c[:-6] for c in cols if c.endswith("_value") and c[:-6] + "_utilisation" in cols]
            cols = [c for c in cols if not (c.endswith("_value") or c.endswith("_utilisation")) or c[:c.rfind("_")] not in checks]
            k = cols.index("verdict") + 1
            cols = cols[:k] + ["ID_value, ID_utilisation for ID in " + ", ".join(checks)] + cols[k:]
            rows = [c.replace("roller_row1_", "roller_rowN_") for c in files["rl-sweep.csv"] if c.startswith("roller_row1_")]
            cols = cols[:-1] + ["with a roller <raceway> candidate " + ", ".join(rows) + " for each roller row N"] + cols[-1:]
        out.append(".TP\n.I %s\n%s\n.br\nColumns: %s." % (esc(name, True), fill([what]),
                                                          ", ".join("\\fB" + esc(c, True) + "\\fR" if " " not in c
                                                                    else fill([c]) for c in cols)))
    kinds = [re.escape(n[5:]).replace("CYCLE", "[a-z0-9_.-]+") for _, n, _ in CSV_FILES if n.startswith("BASE-")]
    left = sorted(f for f in files if f.startswith(("wc-", "hy-", "mk-"))
                  and not any(re.fullmatch(k, f[3:]) for k in kinds))
    if left:
        raise SystemExit("manpages.py: CSV files the manual does not describe: %s (add them to CSV_FILES)" % ", ".join(left))
    return "\n".join(out) + "\n"


def dist_roff(j, prefix=""):
    out = []
    for k, v in j.items():
        p = prefix + k
        if isinstance(v, dict) and set(v) == {"value", "unit"}:
            out.append(p + " (" + v["unit"] + ")")
        elif isinstance(v, dict):
            out.extend(dist_roff(v, p + "."))
        elif isinstance(v, list) and v and isinstance(v[0], dict):
            out.extend(dist_roff(v[0], p + "[]."))
        else:
            out.append(p)
    return out


def results_page(slewlife):
    files, dist = csv_headers(slewlife)
    keys = ", ".join("\\fB" + esc(k, True) + "\\fR" for k in dist_roff(dist))
    return page("slewlife-results", "5", "File Formats",
                "the outputs of slewlife: the JSON results, the CSV files and the distribution JSON",
                "slewlife-results.5.md",
                {"JSON": ResultsSchema(RESULTS_SCHEMA).roff(), "CSV": csv_roff(files),
                 "DISTRIBUTION": ".PP\nKeys: " + keys + "."})


# ---- slewlife(1): the option tables of the command line, read through --help ------------------
COMMON = ("quiet", "verbose", "help")
OPTION = re.compile(r"^  (?:-(\w), |    )(--[a-z][a-z-]*(?:=\S+)?(?: --[a-z][a-z-]*(?:=\S+)?)*)( {2,})(\S.*)$")


def help_text(slewlife, args, whole=False):
    """what `slewlife ARGS` prints up to its first blank line (the exit statuses follow it)"""
    r = subprocess.run([slewlife] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if r.returncode != 0:
        raise SystemExit("manpages.py: %s %s failed (exit %d)" % (slewlife, " ".join(args), r.returncode))
    text = r.stdout.decode("utf-8")
    return text if whole else text.split("\n\n")[0]


def read_usage(text):
    """a command's --help, printed from its option table (cli_usage_print): the command, its
    operands and its options as {letter, spellings [(name, value)], help}"""
    lines = text.split("\n")
    m = re.match(r"usage: slewlife (\S+) (.*)$", lines[0])
    if not m:
        raise SystemExit("manpages.py: not a usage line: %r" % lines[0])
    options, column = [], None
    for line in lines[1:]:
        o = OPTION.match(line)
        if line == "  -q, --quiet  -v, --verbose  -h, --help":
            continue
        if o and (column is None or line[:column].strip()):
            column = len(line) - len(o.group(4))
            spellings = [tuple((w[2:] + "=").split("=", 1)) for w in o.group(2).split(" ")]
            options.append({"letter": o.group(1), "spellings": [(n, v.rstrip("=")) for n, v in spellings],
                            "help": o.group(4)})
        elif options and line.startswith(" " * column) and line.strip():
            options[-1]["help"] += " " + line.strip()
        elif options:
            raise SystemExit("manpages.py: slewlife %s --help: a line that is no option: %r" % (m.group(1), line))
    return m.group(1), m.group(2), options


def words_roff(text):
    """usage words: --options bold, VALUES italic, the rest as it is"""
    out, i = [], 0
    for t in re.finditer(r"(?<![\w.])--?[a-z][a-z-]*|[A-Z][A-Za-z0-9_]*(?:\.[a-z]+)?", text):
        out.append(esc(text[i:t.start()]))
        font = "B" if t.group(0).startswith("-") else "I"
        out.append("\\f%s%s\\fR" % (font, esc(t.group(0)).replace("-", "\\-")))
        i = t.end()
    return "".join(out) + esc(text[i:])


def help_roff(text):
    """an option's help as a sentence: capitalised, ended by a full stop, options bold, a lone -
    (standard output) a minus"""
    text = text[:1].upper() + text[1:]
    if not text.endswith("."):
        text += "."
    out = esc(text)
    out = re.sub(r"(?<![\w.+-])--?[a-z][a-z-]*", lambda t: "\\fB" + t.group(0).replace("-", "\\-") + "\\fR", out)
    out = re.sub(r"(?<![\w-])-(?![\w-])", "\\-", out)
    return "\n".join(lines_of(out))


def option_roff(o, note):
    if note[:1] == [INSTEAD]:
        return option_roff(dict(o, help=""), note[1:])
    spell = ", ".join("\\fB\\-\\-%s\\fR%s" % (n.replace("-", "\\-"), "=" + words_roff(v) if v else "")
                      for n, v in o["spellings"])
    if o["letter"]:
        spell = "\\fB\\-%s\\fR, " % o["letter"] + spell
    text = [help_roff(o["help"])] if o["help"] else []
    return "\n".join([".TP", spell] + text + ([fill(note)] if note else []))


def options_roff(command, options, notes):
    names = {"--" + n for o in options for n, _ in o["spellings"]}
    for n in notes:
        if n not in names:
            raise SystemExit("manpages.py: slewlife.1.md has a note on %s, which `slewlife %s --help` does not list"
                             % (n, command))
    out = []
    for o in options:
        note = [w for n, _ in o["spellings"] for w in notes.get("--" + n, [])]
        out.append(option_roff(o, note))
    return "\n".join(out) + "\n"


def cmd_page(slewlife):
    general = help_text(slewlife, ["--help"], whole=True)
    block = re.search(r"\ncommands [^\n]*\n((?:  [^\n]*\n)+)", general)
    names = re.findall(r"(?m)^  ([a-z]+) ", block.group(1)) if block else []
    if not names or "--version" not in general or "COMMAND --help" not in general:
        raise SystemExit("manpages.py: slewlife --help lists no commands, or no --help and --version")
    synopsis, common, parts = [], None, {}
    md = open(os.path.join(HERE, "slewlife.1.md"), encoding="utf-8").read()
    for name in names:
        command, operands, options = read_usage(help_text(slewlife, [name, "--help"]))
        own = [o for o in options if o["spellings"][0][0] not in COMMON]
        if len(own) < len(options):
            common = [o for o in options if o["spellings"][0][0] in COMMON]
        synopsis.append("\\fBslewlife %s\\fR %s\n.br" % (command, words_roff(operands)))
        if "@@OPTIONS %s@@" % command not in md:
            raise SystemExit("manpages.py: slewlife.1.md has no @@OPTIONS %s@@" % command)

        def part(notes, command=command, own=own):
            head = ".SS %s\n" % command
            if not own:
                if notes:
                    raise SystemExit("manpages.py: notes on %s, which has no options of its own" % command)
                return head + ".PP\nOnly the options of every command.\n"
            return head + options_roff(command, own, notes)
        parts["OPTIONS " + command] = part
    if common is None:
        raise SystemExit("manpages.py: no command's --help lists -q, -v and -h with their help")
    synopsis.append("\\fBslewlife\\fR [\\fICOMMAND\\fR] \\fB\\-\\-help\\fR\n.br\n\\fBslewlife \\-\\-version\\fR")
    parts["SYNOPSIS"] = "\n".join(synopsis) + "\n"
    parts["COMMON"] = lambda notes: options_roff("run", common, notes)
    return page("slewlife", "1", "User Commands",
                "size the slewing bearing of a hydraulic excavator and predict its fatigue life", "slewlife.1.md", parts)


# ---- main -----------------------------------------------------------------------------------
def compare_or_update(path, text, update):
    current = open(path, encoding="utf-8").read() if os.path.exists(path) else ""
    if update:
        if current != text:
            with open(path + ".tmp", "w", encoding="utf-8") as f:
                f.write(text)
            os.replace(path + ".tmp", path)
            print("%s: updated" % os.path.relpath(path, ROOT))
        return 0
    if current == text:
        return 0
    sys.stdout.writelines(difflib.unified_diff(current.splitlines(True), text.splitlines(True),
                                               os.path.relpath(path, ROOT), "generated"))
    print("%s differs from what src/cli/manpages.py generates: run it with --update and commit the page"
          % os.path.relpath(path, ROOT), file=sys.stderr)
    return 1


def main(argv):
    args = [a for a in argv[1:] if a != "--update"]
    update = "--update" in argv
    if args[:1] == ["case"] and len(args) == 1:
        return compare_or_update(os.path.join(HERE, "slewlife-case.5"), case_page(), update)
    if args[:1] == ["results"] and len(args) == 2:
        return compare_or_update(os.path.join(HERE, "slewlife-results.5"), results_page(os.path.abspath(args[1])), update)
    if args[:1] == ["cmd"] and len(args) == 2:
        return compare_or_update(os.path.join(HERE, "slewlife.1"), cmd_page(os.path.abspath(args[1])), update)
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
