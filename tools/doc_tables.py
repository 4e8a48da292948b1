#!/usr/bin/python3
"""make docs / the doc_tables test: the names and tables of README.md and docs/method.md
against `rfptbench describe --json`, so they are typed once (in the code).

- The README's gain table (between `<!-- describe: gains -->` and `<!-- end describe -->`)
  is generated: --write rewrites it, --check (the default) fails when it differs.
- The robustness keys: each key of describe's scenario_keys is named (`key`) in the
  README's "Robustness models" section, and the sensor's, actuator's and plant's in method
  §9 too (it gives the disturbance terms as formulas); where the README gives a unit right
  after a key (`noise_q` [m], `lag` τ_a [s]) it is the key's unit on the paper's plant.
- The metrics: each is named in the README's `summary.json` table and in method §6 or §9,
  and every row of method §9's metric table is one.
- The trace columns: the README's paragraph on trace.csv names each per-axis group of the
  paper's plant as `<group>*_<unit>` (qN*_m) and only existing ones; its theta_ examples
  are columns.
Usage: tools/doc_tables.py [--check | --write] [--describe JSON | --rfptbench BIN] [SOURCE_DIR]
Exits 1 naming each drift (--check), 2 when describe cannot be read.
"""
import argparse
import os
import re
import sys

import rfpt_describe

BEGIN = "<!-- describe: {} (tools/doc_tables.py; `make docs` rewrites it) -->"
END = "<!-- end describe -->"
PAPER_PLANT = "coupled_vdp"


def num(v):
    """A gain's number as the README writes it: 10, 0.1, 300, 1e-8, −1e6."""
    if v == 0:
        return "0"
    if 1e-3 <= abs(v) < 1e3:
        text = f"{v:g}"
    else:
        mantissa, exponent = f"{v:e}".split("e")
        mantissa = mantissa.rstrip("0").rstrip(".")
        text = f"{mantissa}e{int(exponent)}"
    return text.replace("-", "−", 1) if text.startswith("-") else text


def gain_table(desc):
    names = rfpt_describe.controllers(desc)
    rows = ["| gain | unit | default | valid | tuned over (log) | controllers |",
            "|---|---|---:|---|---|---|"]
    for g in desc["gains"]:
        if g["min"] is None:
            valid = "any"
        else:
            valid = (">" if g["min_exclusive"] else "≥") + " " + num(g["min"])
        if g["max"] is not None:
            valid += ("" if valid == "any" else ",") + " ≤ " + num(g["max"])
        if g["tunable"]:
            tuned = f"[{num(g['tune_min'])}, {num(g['tune_max'])}]"
            tuned += "" if g["log_scale"] else " (linear)"
        else:
            tuned = "not tuned"
        having = [c["name"] for c in desc["controllers"] if g["name"] in c["gains"]]
        users = "all" if having == names else ", ".join(having)
        rows.append(f"| `{g['name']}` | {g['unit']} | {num(g['default'])} | {valid} | "
                    f"{tuned} | {users} |")
    return rows


def section(text, heading_re):
    """The text of the first section whose heading matches, up to the next heading of the
    same or a higher level."""
    m = re.search(r"(?m)^(#+)\s+" + heading_re + r".*$", text)
    if not m:
        return None
    level = len(m.group(1))
    rest = text[m.end():]
    end = re.search(r"(?m)^#{1,%d}\s" % level, rest)
    return rest[:end.start()] if end else rest


def generated(text, name, rows, problems, where):
    """`text` with the block `name` replaced by `rows`; a missing block is a problem."""
    begin = BEGIN.format(name)
    a = text.find(begin)
    b = text.find(END, a)
    if a < 0 or b < 0:
        problems.append(f"{where}: no generated block {begin!r} … {END!r}")
        return text
    return text[:a + len(begin)] + "\n" + "\n".join(rows) + "\n" + text[b:]


def named(text, key):
    """Whether `key` is written as code in `text` (`key`, `[section] key`, `key = …`)."""
    return re.search(r"`(?:\[[^\]`]+\] )?" + re.escape(key) + r"(?: = [^`]*)?`", text)


def check_keys(desc, readme, method, problems):
    robust = section(readme, r"Robustness models")
    nine = section(method, r"9\.")
    if robust is None or nine is None:
        problems.append("README.md has no \"Robustness models\" section or docs/method.md "
                        "no §9")
        return
    for k in desc["scenario_keys"]:
        key = k["key"]
        places = [("README.md, \"Robustness models\"", robust)]
        if not k["section"].startswith("disturbance"):
            places.append(("docs/method.md §9", nine))
        for where, text in places:
            if not named(text, key):
                problems.append(f"{where} does not name the key [{k['section']}] {key}")
        unit = k["unit_by_plant"][PAPER_PLANT]
        for m in re.finditer(r"`" + re.escape(key) + r"`(?: [^\s`\[]+)? \[([^\]]+)\]", robust):
            if unit and m.group(1) != unit:
                problems.append(f"README.md, \"Robustness models\": `{key}` [{m.group(1)}], "
                                f"but describe gives [{k['section']}] {key} in {unit}")


def check_metrics(desc, readme, method, problems):
    metrics = rfpt_describe.metrics(desc)
    summary = section(readme, r"`summary\.json`") or ""
    table = "\n".join(ln for ln in summary.splitlines() if ln.startswith("|"))
    six, nine = section(method, r"6\.") or "", section(method, r"9\.") or ""
    for m in metrics:
        if not named(table, m):
            problems.append(f"README.md's summary.json table does not name the metric {m}")
        if not (named(six, m) or named(nine, m)):
            problems.append(f"docs/method.md §6/§9 does not name the metric {m}")
    for row in re.findall(r"(?m)^\| `([^`]+)` \|", nine):
        if row not in metrics:
            problems.append(f"docs/method.md §9's metric table has {row}, which is not a "
                            f"metric (describe: {', '.join(metrics)})")


def check_trace(desc, readme, problems):
    summary = section(readme, r"`summary\.json`") or ""
    summary = summary[summary.find("`trace.csv`"):]  # the paragraph on the trace
    groups = rfpt_describe.plant(desc, PAPER_PLANT)["trace_column_groups"]
    patterns = {}
    for name, cols in groups.items():
        if name in ("t", "theta"):
            continue
        patterns[re.sub(r"^(\D+)1_", r"\1*_", cols[0])] = name
    if f"`{groups['t'][0]}`" not in summary:
        problems.append(f"README.md's trace columns do not name {groups['t'][0]}")
    for p in patterns:
        if f"`{p}`" not in summary:
            problems.append(f"README.md's trace columns do not name {p} (describe: "
                            f"{', '.join(groups[patterns[p]])})")
    for w in re.findall(r"`([A-Za-z]+\*_[A-Za-z0-9]+)`", summary):
        if w not in patterns:
            problems.append(f"README.md's trace columns name {w}, which "
                            f"{PAPER_PLANT} does not have")
    for w in re.findall(r"`(theta_[a-z0-9]+)`", summary):
        if w != "theta_err" and w not in groups["theta"]:
            problems.append(f"README.md's trace columns name {w}, which {PAPER_PLANT} "
                            "does not have")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--check", action="store_true", help="fail on drift (the default)")
    mode.add_argument("--write", action="store_true", help="rewrite the generated tables")
    rfpt_describe.add_arguments(p)
    p.add_argument("source_dir", nargs="?", default=os.path.join(rfpt_describe.HERE, ".."))
    args = p.parse_args()
    try:
        desc = rfpt_describe.load(args)
    except rfpt_describe.DescribeError as e:
        print(f"doc_tables: error: {e}", file=sys.stderr)
        return 2
    readme_path = os.path.join(args.source_dir, "README.md")
    method_path = os.path.join(args.source_dir, "docs", "method.md")
    with open(readme_path, encoding="utf-8") as f:
        readme = f.read()
    with open(method_path, encoding="utf-8") as f:
        method = f.read()
    problems = []
    new_readme = generated(readme, "gains", gain_table(desc), problems, "README.md")
    if args.write and new_readme != readme:
        with open(readme_path + ".tmp", "w", encoding="utf-8") as f:
            f.write(new_readme)
        os.replace(readme_path + ".tmp", readme_path)
        print("doc_tables: rewrote README.md's gain table")
    elif new_readme != readme:
        old = section(readme, "Gains") or ""
        diff = [f"  - {ln}\n  + {nl}" for ln, nl in
                zip([ln for ln in old.splitlines() if ln.startswith("| `")],
                    [ln for ln in gain_table(desc)[2:]]) if ln != nl]
        problems.append("README.md's gain table differs from rfptbench describe --json "
                        "(make docs rewrites it):\n" + "\n".join(diff))
    check_keys(desc, new_readme, method, problems)
    check_metrics(desc, new_readme, method, problems)
    check_trace(desc, new_readme, problems)
    for pr in problems:
        print(f"doc_tables: {pr}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
