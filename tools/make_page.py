#!/usr/bin/python3
"""Write RESULTS_DIR/index.html: one self-contained page with everything a run produced.

Reads summary.json (required; its metadata names the controllers, plants and scenarios),
validate.json, leaderboard/<plant>/leaderboard.json (rfptbench leaderboard, with
tools/leaderboard_figures.py's figures; a plant's full leaderboard is preferred to its
"-quick" one), bench.md and bench_ratios.png (tools/bench_table.py), figures/captions.json
(from tools/figures.py) and videos/<scenario>.mp4; anything optional that is absent is
named on the page instead of leaving a broken element.  All links are relative, so the
folder can be zipped and mailed.  Inline CSS only: no scripts, fonts or CDNs.
"""
import argparse
import datetime
import glob
import html
import json
import math
import os
import re
import sys
from urllib.parse import quote

import plant_labels
import rfpt_describe

# The page's choice of columns: (summary key, column heading, unit, format); "{window}" is the
# scenarios' rms_e_window span, "{unit}" the plants' position unit, both read from
# summary.json. Every key but the timing ones must be a metric of `rfptbench describe --json`.
COLUMNS = [("rms_e", "RMS ‖e‖", "{unit}", ".3g"), ("max_e", "max |e|", "{unit}", ".3g"),
           ("rms_e_window", "RMS ‖e‖ {window}", "{unit}", ".3g"),
           ("theta_err", "‖Θ̂ − Θ‖", "SI", ".3g"), ("ns_per_step", "ns/step", "ns", ".0f")]
TIMING = {"ns_per_step"}  # under the run's timing, not a metric


def check_metric_names(desc):
    """The page's metric keys against describe --json's: a renamed metric is an error, not
    a column of dashes."""
    known = rfpt_describe.metrics(desc)
    unknown = [k for k, *_ in COLUMNS if k not in TIMING and k not in known]
    if unknown:
        raise InputError(f"{', '.join(unknown)}: not a metric of rfptbench describe --json "
                         f"({', '.join(known)})")

CSS = """
body { font: 15px/1.45 system-ui, sans-serif; margin: 0 auto; max-width: 1180px;
       padding: 0 1.2em 3em; color: #1b1b1b; }
h1 { margin-top: 1em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: .2em; margin-top: 2em; }
table { border-collapse: collapse; margin: .8em 0; font-variant-numeric: tabular-nums;
        max-width: 100%; }
td, th { overflow-wrap: break-word; }
p.verdict { font-size: 16px; background: #f5f8fc; border-left: 4px solid #2a6db0;
            padding: .6em .9em; }
th, td { border: 1px solid #c8c8c8; padding: .25em .6em; }
th { background: #f0f0f0; } td.num { text-align: right; }
td.best { font-weight: bold; } td.div { background: #fde2e1; }
tr.pass td.res { background: #dff3df; color: #14591a; font-weight: bold; }
tr.fail td.res { background: #fde2e1; color: #9b1c1c; font-weight: bold; }
.banner { display: inline-block; padding: .3em .8em; border-radius: 4px; font-weight: bold; }
.banner.pass { background: #dff3df; color: #14591a; } .banner.fail { background: #fde2e1; color: #9b1c1c; }
.missing { color: #8a5a00; background: #fff5db; padding: .4em .7em; border-left: 4px solid #e0a800; }
figure { margin: 1.5em 0; } figure img { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { font-size: 14px; color: #333; margin-top: .3em; }
video { max-width: 100%; background: #000; }
nav a { margin-right: 1em; } small { color: #555; } code { background: #f3f3f3; padding: 0 .2em; }
"""


class InputError(Exception):
    pass


def esc(x):
    return html.escape(str(x), quote=True)


def url(*parts):
    return "/".join(quote(p) for p in parts)


def load_json(results, name, required):
    path = os.path.join(results, name)
    if not os.path.exists(path):
        if required:
            raise InputError(f"missing {path}")
        return None
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (ValueError, OSError) as e:
        raise InputError(f"malformed {path}: {e}")


def number(v, fmt):
    """A finite number formatted, or None (nulls and NaN/inf from a diverged run)."""
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        return None
    return format(v, fmt)


# ------------------------------------------------------------------ sections
def ordered(names, first):
    """`names` in the order of `first`, then any others sorted."""
    return [n for n in first if n in names] + sorted(set(names) - set(first))


def metadata(summary, path):
    """The controllers' registry order, the scenarios (by name) and the plants (by model)
    that compare wrote next to the runs."""
    try:
        plants = {p["model"]: p for p in summary["plants"]}
        scenarios = {sc["name"]: sc for sc in summary["scenarios"]}
        controllers = list(summary["controllers"])
        for sc in scenarios.values():
            plants[sc["model"]]
    except (KeyError, TypeError) as e:
        raise InputError(f"malformed {path}: no usable controllers/plants/scenarios metadata "
                         f"({e}); run `rfptbench compare` again")
    return controllers, scenarios, plants


def columns(scenarios, plants):
    spans = {(sc["windows"]["window_start_s"], sc["windows"]["window_end_s"])
             for sc in scenarios.values()}
    if len(spans) == 1:
        a, b = next(iter(spans))
        window = f"{a:g}–{b:g} s"
    else:
        window = "window"  # differs between scenarios: see each scenario's file
    units = {a["unit"] for p in plants.values() for a in p["axes"]}
    unit = units.pop() if len(units) == 1 else "SI"
    return [(k, h.format(window=window), u.format(unit=unit), f) for k, h, u, f in COLUMNS]


def comparison_table(summary, path):
    try:
        runs = {(r["controller"], r["scenario"]): r for r in summary["runs"]}
    except (KeyError, TypeError) as e:
        raise InputError(f"malformed {path}: every run needs controller and scenario ({e})")
    controllers, scenarios, plants = metadata(summary, path)
    ctrls = ordered({c for c, _ in runs}, controllers)
    scens = ordered({s for _, s in runs}, list(scenarios))
    COLUMNS = columns(scenarios, plants)  # noqa: N806  (the table's columns for this folder)

    def value(run, key):
        return (run.get("timing") or {}).get(key) if key == "ns_per_step" else run.get(key)

    # the best (smallest) finite value of each column among runs that did not diverge;
    # not of ns/step: compare's runs share the cores, so its timing is too noisy to rank
    # (the run-time comparison is the benchmark section's)
    best = {}
    for s in scens:
        for key, *_ in COLUMNS:
            if key == "ns_per_step":
                continue
            vals = [value(r, key) for (c, sc), r in runs.items()
                    if sc == s and r.get("diverged_at") is None
                    and number(value(r, key), "g") is not None]
            if vals:
                best[(s, key)] = min(vals)

    out = ["<table class=compare><tr><th rowspan=2>controller</th>"]
    out += [f"<th colspan={len(COLUMNS)}>{esc(s)}</th>" for s in scens]
    out.append("</tr><tr>")
    out += [f"<th>{esc(h)} [{esc(u)}]</th>" for _ in scens for _, h, u, _ in COLUMNS]
    out.append("</tr>")
    for c in ctrls:
        out.append(f"<tr><th>{esc(c)}</th>")
        for s in scens:
            run = runs.get((c, s))
            if run is None:
                out.append(f"<td colspan={len(COLUMNS)}>not run</td>")
                continue
            div = run.get("diverged_at")
            for k, (key, _, _, fmt) in enumerate(COLUMNS):
                v = value(run, key)
                text = number(v, fmt) or "—"
                cls = ["num"]
                if div is not None:
                    cls.append("div")
                    if k == 0:
                        text += f"<br><small>diverged at t = {esc(number(div, '.4g') or div)} s</small>"
                elif v is not None and best.get((s, key)) == v:
                    cls.append("best")
                out.append(f"<td class='{' '.join(cls)}'>{text}</td>")
        out.append("</tr>")
    out.append("</table>")
    return "".join(out), runs


def validate_section(doc, path):
    if doc is None:
        return ("<p class=missing>No <code>validate.json</code> in this folder: the paper's "
                "claims were not checked in this run (run <code>rfptbench validate</code>).</p>")
    try:
        checks = doc["checks"]
        rows = []
        for c in checks:
            ok = bool(c["pass"])
            rows.append(f"<tr class={'pass' if ok else 'fail'}>" + "".join(
                f"<td>{esc(c.get(k, ''))}</td>" for k in ("id", "paper", "check", "measured",
                                                           "threshold"))
                + f"<td class=res>{'pass' if ok else 'FAIL'}</td></tr>")
        all_pass = bool(doc.get("all_pass", all(c["pass"] for c in checks)))
    except (KeyError, TypeError) as e:
        raise InputError(f"malformed {path}: each check needs id and pass ({e})")
    nfail = sum(1 for c in checks if not c["pass"])
    banner = ("<p class='banner pass'>all checks pass</p>" if all_pass else
              f"<p class='banner fail'>{nfail} of {len(checks)} checks fail</p>")
    head = "".join(f"<th>{h}</th>" for h in ("id", "paper", "check", "measured", "threshold",
                                             "result"))
    return f"{banner}<table class=validate><tr>{head}</tr>{''.join(rows)}</table>"


def inline_md(text):
    """Escape, then the few inline Markdown forms a table cell uses: `code`, **bold**."""
    text = esc(text)
    text = re.sub(r"`([^`]+)`", r"<code>\1</code>", text)
    return re.sub(r"\*\*([^*]+)\*\*", r"<b>\1</b>", text)


def markdown_to_html(md):
    """Headings, pipe tables, fenced code and paragraphs: enough for bench.md."""
    out, table, para, code = [], None, [], None

    def cells(line):
        return [c.strip() for c in line.strip().strip("|").split("|")]

    def flush():
        nonlocal table, para
        if para:
            out.append(f"<p>{inline_md(' '.join(para))}</p>")
            para = []
        if table:
            head, aligns, body = table
            row = lambda cs, tag: "<tr>" + "".join(  # noqa: E731
                f"<{tag}{' style=text-align:' + a if a else ''}>{inline_md(c)}</{tag}>"
                for c, a in zip(cs, aligns + [""] * len(cs))) + "</tr>"
            out.append("<table class=bench>" + row(head, "th")
                       + "".join(row(r, "td") for r in body) + "</table>")
            table = None

    for line in md.splitlines():
        if code is not None:
            if line.startswith("```"):
                out.append(f"<pre>{esc(chr(10).join(code))}</pre>")
                code = None
            else:
                code.append(line)
        elif line.startswith("```"):
            flush()
            code = []
        elif line.lstrip().startswith("|"):
            if para:
                flush()
            cs = cells(line)
            if table is None:
                table = [cs, [], []]
            elif not table[1] and not table[2] and all(re.fullmatch(r":?-+:?", c) for c in cs):
                table[1] = ["center" if c.startswith(":") and c.endswith(":") else
                            "right" if c.endswith(":") else "" for c in cs]
            else:
                table[2].append(cs)
        elif re.match(r"#{1,6} ", line):
            flush()
            hashes = line.index(" ")
            level = min(6, hashes + 2)  # '#' becomes <h3>, under the page's <h2> section
            out.append(f"<h{level}>{inline_md(line[hashes:].strip())}</h{level}>")
        elif not line.strip():
            flush()
        else:
            if table:
                flush()
            para.append(line.strip())
    if code is not None:
        out.append(f"<pre>{esc(chr(10).join(code))}</pre>")
    flush()
    return "\n".join(out)


def bench_section(results):
    """The ratios to each plant's bare step as one figure (bench_ratios.png, drawn by
    tools/bench_table.py --figure), and bench.md's tables folded beneath it."""
    path = os.path.join(results, "bench.md")
    if not os.path.exists(path):
        return "<p class=missing>Run time not measured in this run — run <code>make bench</code>.</p>"
    with open(path, encoding="utf-8") as f:
        md = f.read()
    # the first paragraph (where and how it was measured) stays outside the fold
    head, _, rest = md.partition("\n\n")
    if "|" in head:
        head, rest = "", md
    out = [markdown_to_html(head)] if head else []
    if os.path.exists(os.path.join(results, "bench_ratios.png")):
        caption = ("Time per closed-loop step (and per episode step) over its plant's bare "
                   "MuJoCo step measured in the same run, per benchmark (log scale); the "
                   "numbers are in the table below")
        svg = (f" <a href='{url('bench_ratios.svg')}'>SVG</a>"
               if os.path.exists(os.path.join(results, "bench_ratios.svg")) else "")
        out.append(f"<figure id='bench-ratios'><img src='{url('bench_ratios.png')}' "
                   f"alt='{esc(caption)}'><figcaption>{esc(caption)}.{svg}</figcaption>"
                   "</figure>")
    else:
        out.append("<p class=missing>No <code>bench_ratios.png</code> in this folder: the "
                   "ratios are in the table only (<code>tools/bench_table.py --figure</code> "
                   "draws them).</p>")
    out.append("<details class=bench><summary>The run-time tables (bench.md)</summary>"
               + markdown_to_html(rest) + "</details>")
    out.append("<p><small>From <a href='bench.md'>bench.md</a>.</small></p>")
    out.append(peers_part(results))
    return "\n".join(out)


def peers_part(results):
    """The paper's kind of Scilab loop and an Octave one beside `rfptbench run`
    (RESULTS_DIR/bench-peers.md, written by make bench-peers), or how to get it."""
    path = os.path.join(results, "bench-peers.md")
    if not os.path.exists(path):
        return ("<p class=missing>The Scilab and Octave loops were not timed in this run — "
                "<code>make deps-peers</code> once, then <code>make bench-peers</code>.</p>")
    with open(path, encoding="utf-8") as f:
        md = f.read()
    title, _, body = md.partition("\n")
    title = title.lstrip("# ").strip() or "Scilab and Octave beside rfptbench"
    return (f"<h3 id='peers'>{inline_md(title)}</h3>" + markdown_to_html(body.strip()) +
            "<p><small>From <a href='bench-peers.md'>bench-peers.md</a> "
            "(<a href='bench-peers.json'>JSON</a>).</small></p>")


def figures_section(results):
    path = os.path.join(results, "figures", "captions.json")
    doc = load_json(results, os.path.join("figures", "captions.json"), required=False)
    if doc is None:
        return ("<p class=missing>No figures in this folder — run "
                "<code>/usr/bin/python3 tools/figures.py RESULTS_DIR</code>.</p>")
    out = []
    try:
        for fig in doc["figures"]:
            stem, caption = fig["file"], fig["caption"]
            png = os.path.join(results, "figures", stem + ".png")
            if not os.path.exists(png):
                out.append(f"<p class=missing>Figure <code>figures/{esc(stem)}.png</code> is "
                           f"missing ({esc(caption)}).</p>")
                continue
            svg = os.path.exists(os.path.join(results, "figures", stem + ".svg"))
            img = f"<img src='{url('figures', stem + '.png')}' alt='{esc(caption)}'>"
            link = f" <a href='{url('figures', stem + '.svg')}'>SVG</a>" if svg else ""
            out.append(f"<figure id='{esc(stem)}'>{img}<figcaption>{esc(caption)}.{link}"
                       "</figcaption></figure>")
    except (KeyError, TypeError) as e:
        raise InputError(f"malformed {path}: each figure needs file and caption ({e})")
    return "\n".join(out)


def robustness_section(results):
    """RMS‖e‖ of every controller in method §9's scenarios, from RESULTS_DIR/robustness/."""
    path = os.path.join(results, "robustness", "summary.json")
    doc = load_json(results, os.path.join("robustness", "summary.json"), required=False)
    if doc is None:
        return ("<p class=missing>No <code>robustness/summary.json</code> in this folder — run "
                "<code>rfptbench compare -s robustness --out RESULTS_DIR/robustness</code>.</p>")
    try:
        runs = {(r["controller"], r["scenario"]): r for r in doc["runs"]}
        controllers, scenarios, _ = metadata(doc, path)
    except (KeyError, TypeError) as e:
        raise InputError(f"malformed {path}: {e}")
    ctrls = ordered({c for c, _ in runs}, controllers)
    scens = ordered({s for _, s in runs}, list(scenarios))
    out = ["<table class=robust><tr><th>controller</th>"]
    out += [f"<th>{esc(s)}</th>" for s in scens]
    out.append("</tr>")
    for c in ctrls:
        out.append(f"<tr><th>{esc(c)}</th>")
        for s in scens:
            run = runs.get((c, s))
            if run is None:
                out.append("<td>not run</td>")
            elif run.get("diverged_at") is not None:
                t = number(run["diverged_at"], ".3g") or "?"
                out.append(f"<td class='num div'>diverged at {esc(t)} s</td>")
            else:
                out.append(f"<td class=num>{esc(number(run.get('rms_e'), '.3g') or '—')}</td>")
        out.append("</tr>")
    out.append("</table>")
    about = "; ".join(f"<b>{esc(n)}</b>: {esc(sc.get('description', ''))}"
                      for n, sc in scenarios.items())
    return ("<p>RMS ‖e‖ [m] of the true tracking error in the robustness scenarios of "
            "method §9 (each a variation of <code>disturbed</code>); red: the run diverged. "
            f"{about}.</p>" + "".join(out))


def tuned_section(results):
    """Default vs tuned gains (method §11): RESULTS_DIR/summary.json beside
    RESULTS_DIR/tuned-gains/summary.json (compare --gains), and the tuning's own held-out
    report RESULTS_DIR/tuned/report.md when `make tune` wrote one."""
    def runs_of(rel):
        doc = load_json(results, rel, required=False)
        if doc is None:
            return None
        try:
            return {(r["controller"], r["scenario"]): r for r in doc["runs"]}, doc
        except (KeyError, TypeError) as e:
            raise InputError(f"malformed {os.path.join(results, rel)}: {e}")

    default = runs_of("summary.json")
    robust = runs_of(os.path.join("robustness", "summary.json"))
    tuned = runs_of(os.path.join("tuned-gains", "summary.json"))
    if tuned is None:
        return ("<p class=missing>No <code>tuned-gains/summary.json</code> in this folder — run "
                "<code>rfptbench compare --gains scenarios/tuned --out "
                "RESULTS_DIR/tuned-gains</code>.</p>")
    truns, tdoc = tuned
    controllers, scenarios, _ = metadata(tdoc, os.path.join(results, "tuned-gains"))
    ctrls = ordered({c for c, _ in truns}, controllers)
    scens = ordered({s for _, s in truns}, list(scenarios))

    def cell(run):
        if run is None:
            return "<td>not run</td>"
        if run.get("diverged_at") is not None:
            t = number(run["diverged_at"], ".3g") or "?"
            return f"<td class='num div'>diverged at {esc(t)} s</td>"
        return f"<td class=num>{esc(number(run.get('rms_e'), '.3g') or '—')}</td>"

    # A scenario per pair of rows (default, tuned) and a controller per column: as many
    # columns as controllers, whatever the number of scenarios, so it fits the page.
    out = ["<table class=tuned><tr><th>scenario</th><th>gains</th>"]
    out += [f"<th>{esc(c)}</th>" for c in ctrls]
    out.append("</tr>")
    druns = dict(default[0]) if default else {}
    if robust:
        druns.update(robust[0])
    for sc in scens:
        out.append(f"<tr><th rowspan=2>{esc(sc)}</th><th>default</th>"
                   + "".join(cell(druns.get((c, sc))) for c in ctrls) + "</tr>")
        out.append("<tr class=tuned-row><th>tuned</th>"
                   + "".join(cell(truns.get((c, sc))) for c in ctrls) + "</tr>")
    out.append("</table>")
    reps = sorted({r.get("replicate") for r in truns.values() if r.get("replicate") is not None})
    text = ("<p>RMS ‖e‖ [m] with each scenario's gains (the paper's; the comparison and "
            "robustness runs above) and with the shipped tuned gains "
            "<code>scenarios/tuned/*.toml</code> (<code>make tune</code>: every controller the "
            "same budget of 60 evaluations of 3 training replicates, 0–2, of 5 s runs of "
            "<code>disturbed</code>, NLopt CRS2, method §11), run on held-out replicate "
            f"{esc(', '.join(str(r) for r in reps) or '?')}; red: the run diverged. The tuning "
            "saw the first 5 s only, these runs last 20 s. Only the noisy scenarios (noise, "
            "coloured, realistic) draw differently per replicate; the others are the same run "
            "whatever the replicate.</p>")
    if os.path.exists(os.path.join(results, "tuned", "convergence.png")):
        text += ("<figure><img src='" + url("tuned", "convergence.png") + "' alt='tuning "
                 "convergence'><figcaption>The best training objective after each "
                 "evaluation, per controller (<code>tools/tune_figures.py</code>).</figcaption>"
                 "</figure>")
    report = os.path.join(results, "tuned", "report.md")
    if os.path.exists(report):
        with open(report, encoding="utf-8") as f:
            text += ("<details><summary>The tuning's report: held-out replicates and the other "
                     "scenarios</summary>" + markdown_to_html(f.read()) + "</details>")
    return text + "".join(out)


def shown_leaderboards(results):
    """RESULTS_DIR/leaderboard/<name>/leaderboard.json, one per plant: <plant>'s own, else
    its "<plant>-quick" (make run's reduced one)."""
    found = {}
    for path in sorted(glob.glob(os.path.join(results, "leaderboard", "*", "leaderboard.json"))):
        name = os.path.basename(os.path.dirname(path))
        plant = name.removesuffix("-quick")
        if plant not in found or name == plant:
            found[plant] = path
    return [found[p] for p in sorted(found, key=lambda p: (p != "coupled_vdp", p))]


def leaderboard_section(results):
    """Method §10.1's leaderboards: the verdict rfptbench leaderboard wrote from the numbers,
    the performance profiles, the ranking, P(k beats k'), and leaderboard.md folded."""
    def fmt(v, f=".3f"):
        return "∞" if v is None else format(v, f)  # null: +inf in leaderboard.json

    paths = shown_leaderboards(results)
    if not paths:
        return ("<p class=missing>No leaderboard in this folder — run <code>make "
                "leaderboard</code> (or <code>rfptbench leaderboard STORE… --out "
                "RESULTS_DIR/leaderboard/NAME</code>).</p>")
    out = []
    for path in paths:
        folder = os.path.dirname(path)
        rel = os.path.relpath(folder, results).split(os.sep)
        name = rel[-1]
        doc = load_json(results, os.path.relpath(path, results), required=True)
        try:
            verdict, entries, ranking = doc["verdict"], doc["entries"], doc["ranking"]
            stores = ", ".join(st["name"] for st in doc["stores"])
            ncells, reps, metric = len(doc["cells"]), doc["replicates"], doc["metric"]
            by_name = {e["controller"]: e for e in entries}
            rows = [by_name[c] for c in ranking]
        except (KeyError, TypeError) as e:
            raise InputError(f"malformed {path}: {e}")
        quick = " (the reduced sweep of <code>make run</code>; <code>make leaderboard</code> " \
                "runs the full one)" if name.endswith("-quick") else ""
        out.append(f"<h3 id='leaderboard-{esc(name)}'>{esc(name)}</h3>")
        out.append(f"<p class=verdict>{esc(verdict)}</p>")
        out.append(f"<p><small>{ncells} cells of <code>{esc(stores)}</code> × {reps} paired "
                   f"replicates, metric <code>{esc(metric)}</code>{quick}. Scores are ratios to "
                   "the best median of each cell; the IQM and P(k beats k') intervals are "
                   "stratified bootstrap 95 % intervals, the divergence intervals Wilson's "
                   "(method §10.1).</small></p>")
        table = ["<table class=leaderboard><tr><th>rank</th><th>controller</th>"
                 "<th>IQM score [95 % CI]</th><th>cells won</th><th>profile area</th>"
                 "<th>diverged [95 % Wilson]</th></tr>"]
        for i, e in enumerate(rows):
            lo, hi = e["iqm_ci95"]
            dlo, dhi = e["divergence_wilson95"]
            table.append(
                f"<tr><td class=num>{i + 1}</td><th>{esc(e['controller'])}</th>"
                f"<td class=num>{fmt(e['iqm'])} [{fmt(lo)}, {fmt(hi)}]</td>"
                f"<td class=num>{round(e['share_won'] * ncells)}/{ncells}</td>"
                f"<td class=num>{fmt(e['profile_area'])}</td>"
                f"<td class=num>{e['diverged']}/{e['runs']} "
                f"[{100 * dlo:.0f}, {100 * dhi:.0f}] %</td></tr>")
        table.append("</table>")
        # the profile first, then the ranking, then the other figures
        figures = load_json(results, os.path.join(*rel, "figures.json"), required=False) or []
        figures = sorted(figures, key=lambda f: f.get("file") != "profile")
        for k, fig in enumerate(figures):
            png = os.path.join(folder, fig["file"] + ".png")
            if not os.path.exists(png):
                out.append(f"<p class=missing>Figure <code>{esc(fig['file'])}.png</code> is "
                           "missing.</p>")
            else:
                src, svg = url(*rel, fig["file"] + ".png"), url(*rel, fig["file"] + ".svg")
                out.append(f"<figure><img src='{src}' alt='{esc(fig['caption'])}'>"
                           f"<figcaption>{esc(fig['caption'])}. <a href='{svg}'>SVG</a>"
                           "</figcaption></figure>")
            if k == 0:
                out.append("".join(table))
        if not figures:
            out.append("<p class=missing>No figures beside this leaderboard — run "
                       f"<code>tools/leaderboard_figures.py {esc('/'.join(rel))}</code>.</p>")
            out.append("".join(table))
        md_path = os.path.join(folder, "leaderboard.md")
        if os.path.exists(md_path):
            with open(md_path, encoding="utf-8") as f:
                md = f.read()
            out.append("<details class=leaderboard><summary>All the tables "
                       "(leaderboard.md): P(k beats k'), the score of every cell, what this "
                       "cannot tell</summary>" + markdown_to_html(md) + "</details>")
        links = [f"<a href='{url(*rel, n)}'>{n}</a>" for n in ("leaderboard.json",
                                                               "leaderboard.md")]
        out.append(f"<p><small>Data: {', '.join(links)}.</small></p>")
    return "\n".join(out)


def sweeps_section(results):
    """One part per `rfptbench sweep-report` folder under RESULTS_DIR/sweeps/ (method §10)."""
    reports = sorted(glob.glob(os.path.join(results, "sweeps", "*", "report.json")))
    if not reports:
        return ("<p class=missing>No sweep report in this folder — run <code>rfptbench sweep "
                "SWEEP --db RESULTS_DIR/sweeps/NAME.sqlite</code>, then <code>rfptbench "
                "sweep-report</code> on it.</p>")
    out = []
    for path in reports:
        folder = os.path.dirname(path)
        rel = os.path.relpath(folder, results)
        doc = load_json(results, os.path.relpath(path, results), required=True)
        try:
            name, spec = doc["name"], doc["spec"]
            found, expected = doc["runs_found"], doc["runs_expected"]
            about = (f"{spec.get('description', '')} — scenario <code>{esc(spec['scenario'])}"
                     f"</code>, {found} of {expected} runs"
                     f"{' (incomplete)' if found < expected else ''}, "
                     f"{spec['replicates']} replicates per cell and controller; baseline "
                     f"<code>{esc(doc['baseline'])}</code>.")
        except (KeyError, TypeError) as e:
            raise InputError(f"malformed {path}: {e}")
        out.append(f"<h3 id='sweep-{esc(name)}'>{esc(name)}</h3><p>{about}</p>")
        figures = load_json(results, os.path.join(rel, "figures.json"), required=False) or []
        for fig in figures[:1]:  # the first metric's figure; the others are linked
            src = url(*rel.split(os.sep), f"{fig['file']}.png")
            svg = url(*rel.split(os.sep), f"{fig['file']}.svg")
            out.append(f"<figure><img src='{src}' alt='{esc(fig['caption'])}'>"
                       f"<figcaption>{esc(fig['caption'])}. <a href='{svg}'>SVG</a>"
                       "</figcaption></figure>")
        others = ", ".join(f"<a href='{url(*rel.split(os.sep), f['file'] + '.png')}'>"
                           f"{esc(f['metric'])}</a>" for f in figures[1:])
        md_path = os.path.join(folder, "report.md")
        md = ""
        if os.path.exists(md_path):
            with open(md_path, encoding="utf-8") as f:
                md = f.read()
        out.append("<details class=sweep><summary>Tables (report.md)</summary>"
                   + markdown_to_html(md) + "</details>")
        links = [f"<a href='{url(*rel.split(os.sep), n)}'>{n}</a>"
                 for n in ("report.json", "report.csv", "report.md")]
        out.append(f"<p><small>{'Other metrics: ' + others + '. ' if others else ''}"
                   f"Data: {', '.join(links)}.</small></p>")
    return ("<p>Sweeps over scenario keys with replicates (method §10): per cell and "
            "controller the mean with its 95 % bootstrap interval, the median and the "
            "divergence rate.</p>" + "\n".join(out))


def videos_section(results, scenarios):
    out = []
    for s in scenarios:
        rel = url("videos", f"{s}.mp4")
        out.append(f"<h3>{esc(s)} scenario</h3>")
        if os.path.exists(os.path.join(results, "videos", f"{s}.mp4")):
            out.append(f"<video controls preload='metadata' src='{rel}' width='960'>"
                       f"<a href='{rel}'>{rel}</a></video>")
        else:
            out.append(f"<p class=missing>Video <code>videos/{esc(s)}.mp4</code> was not "
                       "rendered in this run.</p>")
    return "\n".join(out)


def raw_links(results):
    links = [f"<a href='{name}'>{name}</a>"
             for name in ("summary.json", "validate.json", "bench.md", "runs/")
             if os.path.exists(os.path.join(results, name))]
    return "Raw data: " + ", ".join(links) + "."


def build_page(results):
    spath = os.path.join(results, "summary.json")
    summary = load_json(results, "summary.json", required=True)
    if not isinstance(summary, dict) or not isinstance(summary.get("runs"), list):
        raise InputError(f"malformed {spath}: expected {{\"runs\": [...]}}")
    table, runs = comparison_table(summary, spath)
    _, scenarios, plants = metadata(summary, spath)
    validate = validate_section(load_json(results, "validate.json", required=False),
                                os.path.join(results, "validate.json"))
    durations = sorted({r.get("duration_s") for r in runs.values()
                        if number(r.get("duration_s"), "g")})
    steps = sorted({p["timestep_s"] for p in plants.values()})
    about = (f"{len(runs)} runs of {', '.join(format(d, 'g') for d in durations) or '?'} s"
             f" (control cycles of h = {', '.join(format(h, 'g') for h in steps)} s)")
    labels = plant_labels.model_labels(plants)  # two generic models share the name "rigid"
    named = [plant_labels.plant_text(p, labels[m]) for m, p in plants.items()]
    plant_text = "; ".join(
        f"{name} — N = {len(p['axes'])} axes, P = {len(p['parameters'])} parameters, "
        f"initial ‖Θ̂ − Θ‖ = {p['initial_theta_err']:.4g}"
        for name, p in zip(named, plants.values()))
    stamp = datetime.datetime.now().strftime("%Y-%m-%d %H:%M")
    sections = [
        ("leaderboard", "Leaderboard across scenarios (method §10.1)",
         leaderboard_section(results)),
        ("comparison", "Comparison of the controllers",
         f"<p>{esc(about)}. ‖Θ̂ − Θ‖ is the Euclidean norm of the final estimate's error over "
         f"the plant's parameters in their SI units ({esc(plant_text)}). Bold: the best value of a column (not of ns/step: the runs of a compare share the cores, so its wall-clock times are noisy; the run-time comparison is in <a href='#runtime'>Run time</a>); red: the run diverged (its metrics are "
         "those up to divergence, or — if none).</p>" + table),
        ("validate", "The paper's claims (rfptbench validate)", validate),
        ("robustness", "Robustness (method §9)", robustness_section(results)),
        ("tuned", "Tuned gains (method §11)", tuned_section(results)),
        ("sweeps", "Sweeps (method §10)", sweeps_section(results)),
        ("runtime", "Run time", bench_section(results)),
        ("figures", "Figures", figures_section(results)),
        ("videos", "Videos", videos_section(results, list(scenarios))),
    ]
    nav = " ".join(f"<a href='#{k}'>{esc(t.split(' (')[0])}</a>" for k, t, _ in sections)
    body = "\n".join(f"<section id='{k}'><h2>{esc(t)}</h2>\n{c}\n</section>" for k, t, c in sections)
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<link rel="icon" href="data:,">
<title>rfptbench results</title>
<style>{CSS}</style></head>
<body>
<h1>rfptbench results</h1>
<p>RFPT / AIDCR controllers on {esc(", ".join(named))}
(MuJoCo; plants described in docs/method.md). Page written
{esc(stamp)} by <code>tools/make_page.py</code>. {raw_links(results)}</p>
<nav>{nav}</nav>
{body}
</body></html>
"""


def main():
    ap = argparse.ArgumentParser(
        description="Write RESULTS_DIR/index.html from summary.json, validate.json, bench.md, "
                    "figures/ (tools/figures.py) and videos/ of an rfptbench results folder.")
    ap.add_argument("results_dir", metavar="RESULTS_DIR", help="folder written by rfptbench compare")
    rfpt_describe.add_arguments(ap)
    args = ap.parse_args()
    prog = os.path.basename(sys.argv[0])
    try:
        try:
            check_metric_names(rfpt_describe.load(args))
        except rfpt_describe.DescribeError as e:
            raise InputError(str(e))
        page = build_page(args.results_dir)
    except InputError as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return 2
    path = os.path.join(args.results_dir, "index.html")
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        f.write(page)
    os.replace(path + ".tmp", path)
    print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
