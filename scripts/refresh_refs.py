#!/usr/bin/env python3
"""Refreshes the referenced numbers of the findings texts under results/ after a rerun.

  scripts/refresh_refs.py [RESULTS]     (default: results)

Every number followed by `<!-- ref: FILE | ... -->` is rewritten to its file's current value at the digits
it was printed with, and each change is printed (FILE:LINE: old -> new), so that the prose around it can be
reread: a sentence whose numbers moved may no longer say what they show (ranges whose ends swap, "better"
that became "worse"). References it cannot read are printed and left as they are; the claims test
(tests/results/claims_test.cpp, CTest `Claims`) is the judge, this script only saves the typing. Its lookup
mirrors the test's: a CSV row by key=value and a column, a JSON pointer, re:REGEX (group 1), a trailing xF
scale. `paper:FILE` references (the papers' tables, which do not change) are skipped. The generated
reports (report.md, select.md, twin.md) are not touched.
"""
import csv, json, re, sys, os
results = sys.argv[1] if len(sys.argv) > 1 else "results"
papers = os.environ.get("TRAITBENCH_PAPER_TABLES", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "paper-tables"))
claim = re.compile(r"((?:−|-)?)((?:[0-9]{1,3}(?:,[0-9]{3})+|[0-9]+)(?:\.[0-9]+)?)([^<0-9\n]{0,16})<!-- ref: ([^>]*?) -->")
def lookup(ref):
    fields = [f.strip() for f in ref.split("|")]
    scale = 1.0
    if len(fields) >= 2 and len(fields[-1]) > 1 and fields[-1][0] == "x":
        try: scale = float(fields[-1][1:]); fields.pop()
        except ValueError: pass
    f0 = fields[0]
    path = os.path.join(papers, f0[6:].strip()) if f0.startswith("paper:") else os.path.join(results, f0)
    if not os.path.exists(path): return None
    sel = fields[1]
    if path.endswith(".csv") and not sel.startswith("re:"):
        rows = list(csv.DictReader(open(path, newline="")))
        keys = [kv.split("=", 1) for kv in sel.split(",")]
        hit = [r for r in rows if all(r.get(k) == v for k, v in keys)]
        if len(hit) != 1: return None
        return float(hit[0][fields[2]]) * scale
    if path.endswith(".json") and not sel.startswith("re:"):
        j = json.load(open(path))
        for part in sel.split("/")[1:]:
            part = part.replace("~1", "/").replace("~0", "~")
            j = j[int(part)] if isinstance(j, list) else j[part]
        return float(j) * scale
    text = open(path).read()
    rx = sel[3:]
    m = re.search(rx, text)
    if not m: return None
    return float(m.group(1)) * scale
def fmt(v, decimals, thousands):
    s = f"{abs(v):,.{decimals}f}" if thousands else f"{abs(v):.{decimals}f}"
    return s
for root, _, files in os.walk(results):
    for name in files:
        if not name.endswith(".md") or name in ("report.md", "select.md", "twin.md"): continue
        p = os.path.join(root, name)
        text = open(p).read()
        out, last, changed = [], 0, 0
        for m in claim.finditer(text):
            sign, num, unit, ref = m.groups()
            if ref.strip().startswith("paper:"): continue
            try: v = lookup(ref)
            except Exception as e: v = None
            if v is None:
                print(f"{p}: cannot read {ref}"); continue
            plain = num.replace(",", "")
            dec = len(plain.split(".")[1]) if "." in plain else 0
            printed = (-1 if sign else 1) * float(plain)
            if abs(round(v, dec) - printed) < 0.5 * 10 ** -dec: continue
            new_sign = ("−" if sign == "−" else "-") if v < 0 and round(v, dec) != 0 else ""
            new = new_sign + fmt(v, dec, "," in num)
            line = text.count("\n", 0, m.start()) + 1
            print(f"{os.path.relpath(p, results)}:{line}: {sign}{num}{unit} -> {new}{unit}")
            out.append(text[last:m.start()]); out.append(new + unit + "<!-- ref: " + ref + " -->"); last = m.end(); changed += 1
        if changed:
            out.append(text[last:]); open(p, "w").write("".join(out))
