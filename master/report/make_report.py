#!/usr/bin/env python3
"""The HTML report of an evosig run: make_report.py RUN_DIR -> RUN_DIR/report/index.html.

    make_report.py RUN_DIR [--out DIR] [--traces DIR] [--partial TEXT]

--out: where index.html and figures/ go (default RUN_DIR/report); --traces: the replays' trace CSVs
and results (written by `evosig-master report`; see replays.py); --partial: the run has not finished,
TEXT says how far it got (shown in a banner).

Reads only files the C++ side wrote: RUN_DIR/config.textproto and RUN_DIR/results/ (the stage
CSVs, and stats/, kde/ and beneficial.csv from evosig::analysis::WriteStatistics). One
self-contained page: figures are embedded as base64 PNG; every figure is also written as SVG to
RUN_DIR/report/figures/<figure id>.svg.

Tables use the standard library only; figures need numpy and matplotlib (Agg). If either cannot
be imported, every table is still written, the page says why the figures were skipped, and the
exit status is 3. Any missing input gives a note in its section, never a crash.
Exit status: 0 report complete, 3 report without figures, 2 bad usage.
"""

import argparse
import base64
import csv
import fnmatch
import json
import html
import io
import math
import os
import platform
import re
import sys

EXIT_WITHOUT_FIGURES = 3

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    FIGURES_ERROR = None
except Exception as error:  # ImportError, or a broken installation
    np = plt = matplotlib = None
    FIGURES_ERROR = f"{type(error).__name__}: {error}"

# The encodings in the report's order, with their labels: results/schema.json's "encodings" (the C++
# registry, common/genome/encoding.h, written by the master) replaces these when the run has it;
# these are the paper's five, for a run written before it did.
ENCODINGS = ["direct", "cpg", "cpg-fb", "ann", "supg"]
LABEL = {"direct": "Direct", "cpg": "CPG", "cpg-fb": "CPG-f/b", "ann": "ANN", "supg": "SUPG"}
PAPER_ENCODINGS = tuple(ENCODINGS)  # the five the paper reports numbers for (its rows are always shown)
COLOR = {"direct": "#1f77b4", "cpg": "#2ca02c", "cpg-fb": "#9467bd", "ann": "#d62728",
         "supg": "#ff7f0e"}
SCENARIO = {1: "Scenario 1: right-middle leg removed",
            2: "Scenario 2: right- and left-middle legs removed",
            3: "Scenario 3: right-middle and left-rear legs removed"}
SUPPLEMENT_TABLE = {1: "S3", 2: "S4", 3: "S5"}

# The paper's numbers a reproduction is read against, with their sources: paper_numbers.json (beside
# this script; checked against docs/protocol.md §9 by tests/report/paper_numbers_test.py).
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "paper_numbers.json"), encoding="utf-8") as _f:
    PAPER = json.load(_f)
PAPER_FINAL_DISPLACEMENT = {e: tuple(v) for e, v in PAPER["final_displacement"]["values"].items()}
PAPER_SIGNATURE = {e: tuple(v) for e, v in PAPER["signature_k1"]["values"].items()}  # (decrement %, f2)
PAPER_SUPG_RECOVERY = {int(s): g for s, g in PAPER["supg_recovery_generations"]["values"].items()}
PAPER_F2_LOW_INTENSITY = PAPER["f2_low_intensity"]["values"]
PAPER_GAIT_FREQUENCY = {**{e: f"{hz} ({PAPER['gait_frequency']['fixed_note']})"
                           for e, hz in PAPER["gait_frequency"]["fixed"].items()},
                        **{e: f"{m:.2f} ± {iqr:.2f}" for e, (m, iqr) in PAPER["gait_frequency"]["values"].items()}}
# The paper's Fig. 7: "contours encompass a 0.025 % or higher density of mutants" (per grid cell).
CONTOUR_CELL_MASS = 0.00025


# ---------------------------------------------------------------------------------------------
# Reading


def read_csv(path):
    """Rows of a CSV as dicts, or None if the file is absent."""
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def load_schema(results):
    """results/schema.json: the one declaration of every table (file or pattern -> columns), which the
    C++ writes beside them; None for a run directory written before it existed."""
    path = os.path.join(results, "schema.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        schema = json.load(f)
    use_encodings(schema.pop("encodings", None))
    return schema


def use_encodings(registered):
    """Takes the order and labels of the encodings from the schema's list, if it has one."""
    if registered:
        ENCODINGS[:] = [e["name"] for e in registered]
        LABEL.clear()
        LABEL.update({e["name"]: e["label"] for e in registered})


def read_result_table(results, schema, name, uses=()):
    """Rows of results/NAME as dicts, or None if absent. The file's header must be the one the schema
    declares for it, and every column this script uses (`uses`) must be declared, or the report stops
    saying which: a renamed column fails here, not as a KeyError deep in a figure."""
    path = os.path.join(results, name)
    rows = read_csv(path)
    if rows is None or schema is None:
        return rows
    declared = next((cols for pattern, cols in schema.items() if fnmatch.fnmatchcase(name, pattern)), None)
    if declared is None:
        raise ValueError(f"results/schema.json declares no table {name}")
    with open(path, newline="") as f:
        header = next(csv.reader(f), [])
    if header != declared:
        raise ValueError(f"{name}: header {header} differs from results/schema.json {declared}")
    missing = [c for c in uses if c not in declared]
    if missing:
        raise ValueError(f"{name}: the report uses columns {missing} that results/schema.json does not declare")
    return rows


def num(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return float("nan")


def ordered(encodings):
    """The registry's order (ENCODINGS), then any other name alphabetically (as the C++ side orders them)."""
    known = [e for e in ENCODINGS if e in encodings]
    return known + sorted(e for e in encodings if e not in ENCODINGS)


def label(encoding):
    return LABEL.get(encoding, encoding)


class Run:
    def __init__(self, run_dir):
        self.dir = run_dir
        results = os.path.join(run_dir, "results")
        stats = os.path.join(results, "stats")
        self.results = results
        config_path = os.path.join(run_dir, "config.textproto")
        self.config = open(config_path).read() if os.path.exists(config_path) else None
        self.surrogate = is_surrogate(run_dir, self.config)
        # Every table through the schema the C++ wrote beside them (results/schema.json).
        schema = load_schema(results)

        def table(name, uses=()):
            return read_result_table(results, schema, name, uses)

        self.scale = table("stats/scale.csv")
        self.timeline = table("stats/performance_timeline.csv")
        self.recovery_timeline = table("stats/recovery_timeline.csv")
        self.medians = table("stats/medians.csv")
        self.kruskal = table("stats/kruskal_wallis.csv")
        self.samples_rows = table("stats/samples.csv")
        self.beneficial = table("beneficial.csv")
        self.kde_summary = table("kde/summary.csv")
        self.champions = table("champions.csv", ["encoding", "replicate", "gait"])
        self.unchanged = table("stats/unchanged_mutants.csv")
        self.signature_medians = table("stats/signature_medians.csv")
        self.evolution = None  # read on demand (genome_size_figures): one row per run and generation
        self.read_table = table
        self.pairwise = {}
        for name in ["s1_final_performance", "s2_beneficial_mutations",
                     "s2_beneficial_mutations_strict", "s3_recovery_scenario1",
                     "s4_recovery_scenario2", "s5_recovery_scenario3"]:
            self.pairwise[name] = table(f"stats/{name}.csv")
        self.samples = {}  # quantity -> encoding -> [values]
        for row in self.samples_rows or []:
            self.samples.setdefault(row["quantity"], {}).setdefault(row["encoding"], []).append(
                num(row["value"]))
        self.median = {}  # (quantity, encoding) -> row
        for row in self.medians or []:
            self.median[(row["quantity"], row["encoding"])] = row

    def kde_path(self, encoding, intensity_label):
        return os.path.join(self.results, "kde", f"signature_{encoding}_k{intensity_label}.csv")

    def intensities(self):
        """Intensity labels as the C++ side formats them ({:g}), ascending."""
        values = sorted({num(r["intensity"]) for r in self.kde_summary or []})
        return [format(v, "g") for v in values]

    def scenarios(self):
        found = set()
        for quantity in self.samples:
            if quantity.startswith("generations_to_85_scenario"):
                found.add(int(quantity[len("generations_to_85_scenario"):]))
        return sorted(found)


# ---------------------------------------------------------------------------------------------
# HTML pieces


def esc(text):
    return html.escape(str(text), quote=True)


def fmt(value, digits=3):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    return f"{value:.{digits}g}"


def fmt_p(p):
    if math.isnan(p):
        return "–"
    if p < 1e-3:
        return f"{p:.1e}".replace("e-0", "e-").replace("e-", " × 10<sup>−") + "</sup>"
    return f"{p:.4f}"


def missing(text):
    return f'<p class="missing">{esc(text)}</p>\n'


def table(headers, rows, cls=""):
    out = [f'<table class="{cls}">' if cls else "<table>", "<thead><tr>"]
    out += [f"<th>{h}</th>" for h in headers]
    out.append("</tr></thead><tbody>")
    for row in rows:
        out.append("<tr>" + "".join(f"<td>{c}</td>" for c in row) + "</tr>")
    out.append("</tbody></table>\n")
    return "".join(out)


# ---------------------------------------------------------------------------------------------
# SURROGATE runs (rehearsals, common/eval/surrogate.h): every result is a hash of a genome, not
# physics. The page says so in its title, in a banner, and on every figure (stamp and caption).

SURROGATE = "SURROGATE"


def is_surrogate(run_dir, config_text):
    """The run's config says `surrogate: true`, or its results carry the SURROGATE.txt marker."""
    marked = os.path.exists(os.path.join(run_dir, "results", "SURROGATE.txt"))
    return marked or bool(config_text and re.search(r"^surrogate:\s*true\b", config_text, re.M))


def surrogate_title(text, surrogate):
    return f"{SURROGATE} — {text}" if surrogate else text


def surrogate_banner():
    return (f'<p class="banner"><b>{SURROGATE} run</b>: every number and figure on this page comes '
            f'from the surrogate evaluation (a deterministic hash of each genome, used to rehearse a '
            f'run\'s scale), not from physics. Nothing here is a result about hexapods.</p>\n')


def stamp_surrogate(figure):
    figure.text(0.5, 0.5, SURROGATE, transform=figure.transFigure, ha="center", va="center",
                fontsize=40, color="#d00000", alpha=0.25, rotation=25, zorder=1000,
                gid="surrogate-stamp")
    figure.text(0.01, 0.99, f"{SURROGATE} (not physics)", transform=figure.transFigure, ha="left",
                va="top", fontsize=9, color="#d00000", weight="bold")


class Figures:
    """Renders matplotlib figures to embedded PNG (and SVG files); notes why when it cannot."""

    def __init__(self, out_dir, surrogate=False):
        self.dir = os.path.join(out_dir, "figures")
        self.count = 0
        self.surrogate = surrogate

    def embed(self, fig_id, caption, draw):
        """draw() returns a matplotlib figure, or a string saying which input is missing."""
        if FIGURES_ERROR:
            return missing(f"Figure “{caption}” skipped: {FIGURES_ERROR}")
        result = draw()
        if isinstance(result, str):
            return missing(f"Figure “{caption}”: {result}")
        if self.surrogate:
            stamp_surrogate(result)
            caption = f"{SURROGATE}: {caption}"
        os.makedirs(self.dir, exist_ok=True)
        svg_path = os.path.join(self.dir, fig_id + ".svg")
        result.savefig(svg_path + ".tmp", format="svg", bbox_inches="tight", dpi=150,
                       metadata={"Date": None})
        os.replace(svg_path + ".tmp", svg_path)
        buffer = io.BytesIO()
        result.savefig(buffer, format="png", dpi=110, bbox_inches="tight",
                       metadata={"Software": None})
        plt.close(result)
        self.count += 1
        data = base64.b64encode(buffer.getvalue()).decode("ascii")
        return (f'<figure id="{fig_id}"><img src="data:image/png;base64,{data}" '
                f'alt="{esc(caption)}"><figcaption>{esc(caption)} '
                f'<a href="figures/{fig_id}.svg">SVG</a></figcaption></figure>\n')


# ---------------------------------------------------------------------------------------------
# Figures (each returns a figure, or a string naming what is missing)


def box_plot(ax, groups, ylabel):
    encodings = ordered(list(groups))
    data = [groups[e] for e in encodings]
    parts = ax.boxplot(data, patch_artist=True, widths=0.6, flierprops={"marker": "+"})
    for patch, e in zip(parts["boxes"], encodings):
        patch.set_facecolor(COLOR.get(e, "#888888"))
        patch.set_alpha(0.6)
    ax.set_xticks(range(1, len(encodings) + 1), [label(e) for e in encodings])
    ax.set_ylabel(ylabel)
    ax.grid(axis="y", alpha=0.3)


def draw_performance_timeline(run):
    if not run.timeline:
        return "results/stats/performance_timeline.csv is absent (evolution did not run)"
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    by_encoding = {}
    for row in run.timeline:
        by_encoding.setdefault(row["encoding"], []).append(
            (int(row["generation"]), num(row["median"]), num(row["q1"]), num(row["q3"])))
    for e in ordered(list(by_encoding)):
        g, med, q1, q3 = np.array(sorted(by_encoding[e])).T
        ax.plot(g, med, color=COLOR.get(e), label=label(e))
        ax.fill_between(g, q1, q3, color=COLOR.get(e), alpha=0.15, linewidth=0)
    ax.set_xlabel("generation")
    ax.set_ylabel("champion forward displacement (m)")
    ax.legend(frameon=False)
    ax.grid(alpha=0.3)
    return fig


def draw_samples_box(run, quantity, ylabel, what):
    groups = run.samples.get(quantity)
    if not groups:
        return f"no {quantity} samples in results/stats/samples.csv ({what})"
    fig, ax = plt.subplots(figsize=(5.2, 3.8))
    box_plot(ax, groups, ylabel)
    return fig


def read_kde(path):
    """The density grid as (f2 values, f1 values, density[f1 index, f2 index]); the columns are found
    by name in the header (declared in results/schema.json as kde/signature_*.csv)."""
    with open(path, newline="") as f:
        header = next(csv.reader(f), [])
    missing = [c for c in ("f2", "f1", "density") if c not in header]
    if missing:
        raise ValueError(f"{path}: no column {missing} in its header {header}")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    f2, f1, density = (data[:, header.index(c)] for c in ("f2", "f1", "density"))
    xs = np.unique(f2)
    ys = np.unique(f1)
    return xs, ys, density.reshape(len(ys), len(xs))


def contour_level(xs, ys, density):
    """Density at which a grid cell holds CONTOUR_CELL_MASS of the mutants."""
    cell = (xs[-1] - xs[0]) / (len(xs) - 1) * (ys[-1] - ys[0]) / (len(ys) - 1)
    total = density.sum() * cell
    return CONTOUR_CELL_MASS * total / cell if total > 0 else None


def signature_axes(ax, ys):
    ax.set_xlim(0, 1)
    ax.set_ylim(ys[0], ys[-1])
    ax.set_xlabel("gait diversity $f_2$")


def draw_signature_density(run):
    panels = [e for e in ordered(ENCODINGS + [r["encoding"] for r in run.kde_summary or []])
              if os.path.exists(run.kde_path(e, "1"))]
    if not panels:
        return "no results/kde/signature_*_k1.csv (signature stage did not run at intensity 1)"
    fig, axes = plt.subplots(1, len(panels), figsize=(3.0 * len(panels), 3.3), squeeze=False,
                             sharey=True)
    for ax, e in zip(axes[0], panels):
        xs, ys, density = read_kde(run.kde_path(e, "1"))
        # A raster inside the SVG: 10,000 cells per panel as vectors made the SVG ~10 MB.
        mesh = ax.pcolormesh(xs, ys, density, shading="auto", cmap="viridis", rasterized=True)
        if density.max() > 0:
            ax.contour(xs, ys, density, levels=np.linspace(0, density.max(), 7)[1:-1],
                       colors="white", linewidths=0.6, alpha=0.8)
        med_f1 = run.median.get(("signature_f1_k1", e))
        med_f2 = run.median.get(("signature_f2_k1", e))
        if med_f1 and med_f2:
            ax.plot(num(med_f2["median"]), num(med_f1["median"]), "w+", markersize=9)
        ax.axhline(-1.0, color="white", linestyle=":", linewidth=0.8)
        signature_axes(ax, ys)
        ax.set_title(label(e))
        fig.colorbar(mesh, ax=ax, fraction=0.046, pad=0.02)
    axes[0][0].set_ylabel("performance change $f_1$")
    fig.tight_layout()
    return fig


def draw_signature_intensities(run):
    intensities = run.intensities()
    panels = [e for e in ordered({r["encoding"] for r in run.kde_summary or []})]
    if not panels:
        return "no results/kde/summary.csv (signature stage did not run)"
    styles = ["--", "-", ":", "-."]
    fig, axes = plt.subplots(1, len(panels), figsize=(3.0 * len(panels), 3.3), squeeze=False,
                             sharey=True)
    for ax, e in zip(axes[0], panels):
        handles = []
        for i, k in enumerate(intensities):
            path = run.kde_path(e, k)
            if not os.path.exists(path):
                continue
            xs, ys, density = read_kde(path)
            level = contour_level(xs, ys, density)
            if level is None or not (density.min() < level < density.max()):
                continue
            ax.contour(xs, ys, density, levels=[level], colors=[COLOR.get(e, "k")],
                       linestyles=styles[i % len(styles)], linewidths=1.0 + 0.5 * i)
            handles.append(matplotlib.lines.Line2D([], [], color=COLOR.get(e, "k"),
                                                   linestyle=styles[i % len(styles)],
                                                   linewidth=1.0 + 0.5 * i, label=f"k = {k}"))
            signature_axes(ax, ys)
        ax.set_title(label(e))
        if handles:
            ax.legend(handles=handles, frameon=False, fontsize=8, loc="lower left")
    axes[0][0].set_ylabel("performance change $f_1$")
    fig.tight_layout()
    return fig


def draw_recovery_timeline(run):
    if not run.recovery_timeline:
        return "results/stats/recovery_timeline.csv is absent (damage recovery did not run)"
    by = {}
    for row in run.recovery_timeline:
        by.setdefault(int(row["scenario"]), {}).setdefault(row["encoding"], []).append(
            (int(row["generation"]), num(row["median"]), num(row["q1"]), num(row["q3"])))
    scenarios = sorted(by)
    fig, axes = plt.subplots(1, len(scenarios), figsize=(4.2 * len(scenarios), 3.4),
                             squeeze=False, sharey=True)
    for ax, s in zip(axes[0], scenarios):
        for e in ordered(list(by[s])):
            g, med, q1, q3 = np.array(sorted(by[s][e])).T
            ax.plot(g, med, color=COLOR.get(e), label=label(e))
            ax.fill_between(g, q1, q3, color=COLOR.get(e), alpha=0.12, linewidth=0)
        ax.axhline(0.85, color="k", linestyle=":", linewidth=0.8)
        ax.set_title(SCENARIO.get(s, f"Scenario {s}"), fontsize=9)
        ax.set_xlabel("generation after damage")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("proportion of intact displacement")
    axes[0][0].legend(frameon=False, fontsize=8)
    fig.tight_layout()
    return fig


def draw_recovery_boxes(run, prefix, ylabel):
    scenarios = run.scenarios()
    if not scenarios:
        return "results/stats/samples.csv has no recovery quantities (recovery_summary.csv absent)"
    fig, axes = plt.subplots(1, len(scenarios), figsize=(4.2 * len(scenarios), 3.4),
                             squeeze=False)
    for ax, s in zip(axes[0], scenarios):
        box_plot(ax, run.samples[f"{prefix}{s}"], ylabel)
        ax.set_title(SCENARIO.get(s, f"Scenario {s}"), fontsize=9)
    fig.tight_layout()
    return fig


def gait_matrix(hex_text, steps=334, legs=6):
    packed = bytes.fromhex(hex_text)
    bits = np.unpackbits(np.frombuffer(packed, dtype=np.uint8), bitorder="little")
    return bits[: steps * legs].reshape(steps, legs).T  # legs × time


def draw_champion_gaits(run):
    if not run.champions:
        return "results/champions.csv is absent (evolution has not finished)"
    first = {}
    for row in run.champions:
        e, r = row["encoding"], int(row["replicate"])
        if e not in first or r < int(first[e]["replicate"]):
            first[e] = row
    encodings = ordered(list(first))
    fig, axes = plt.subplots(len(encodings), 1, figsize=(8.0, 0.95 * len(encodings) + 0.6),
                             squeeze=False, sharex=True)
    for ax, e in zip(axes[:, 0], encodings):
        contacts = gait_matrix(first[e]["gait"])
        duration = contacts.shape[1] * 0.015
        ax.imshow(contacts, aspect="auto", cmap="gray_r", interpolation="nearest",
                  extent=(0, duration, 5.5, -0.5), vmin=0, vmax=1)
        ax.set_yticks(range(6), ["RF", "RM", "RR", "LR", "LM", "LF"], fontsize=6)
        ax.set_ylabel(f"{label(e)}\nrep {first[e]['replicate']}", fontsize=8)
    axes[-1, 0].set_xlabel("time (s); black = foot on the ground")
    fig.tight_layout()
    return fig


# ---------------------------------------------------------------------------------------------
# Sections


def pairwise_section(run, key, title):
    rows = run.pairwise.get(key)
    if rows is None:
        return missing(f"{title}: results/stats/{key}.csv is absent.")
    body = []
    for r in rows:
        p = num(r["p_value"])
        cell = fmt_p(p)
        body.append([label(r["encoding_a"]), label(r["encoding_b"]), r["n_a"], r["n_b"],
                     fmt(num(r["U"]), 4), f"<b>{cell}</b>" if p < 0.05 else cell,
                     fmt(num(r["effect_size"]), 2)])
    return (f"<h3>{esc(title)}</h3>\n" +
            table(["Encoding A", "Encoding B", "n<sub>A</sub>", "n<sub>B</sub>", "U (of A)",
                   "p (two-sided)", "effect size U/(n<sub>A</sub>n<sub>B</sub>)"], body))


def kruskal_line(run, quantity):
    for r in run.kruskal or []:
        if r["quantity"] == quantity:
            return (f"<p>Kruskal–Wallis across encodings: H = {fmt(num(r['H']), 4)}, "
                    f"d.f. = {r['df']}, p = {fmt_p(num(r['p_value']))}.</p>\n")
    return ""


def median_iqr(run, quantity, encoding, digits=3, scale=1.0):
    row = run.median.get((quantity, encoding))
    if not row:
        return None
    return (num(row["median"]) * scale, num(row["iqr"]) * abs(scale),
            num(row["q1"]) * scale, num(row["q3"]) * scale)


def agreement(paper_value, run_stats):
    """✓ when the paper's median lies within this run's interquartile range."""
    if run_stats is None or math.isnan(run_stats[0]):
        return "–"
    lo, hi = sorted((run_stats[2], run_stats[3]))
    if lo <= paper_value <= hi:
        return '<span class="ok">✓ within IQR</span>'
    return '<span class="off">✗ outside IQR</span>'


# ---------------------------------------------------------------------------------------------
# Unchanged mutants and genome size (docs/analysis.md, "Unchanged mutants")


def unchanged_by_encoding(run):
    """(encoding, intensity) -> pooled counts over replicates from stats/unchanged_mutants.csv:
    mutants, genome-equal, gait-and-displacement-equal, the predicted share (mean over champions),
    the operator calls and the champions."""
    pooled = {}
    for r in run.unchanged or []:
        c = pooled.setdefault((r["encoding"], num(r["intensity"])),
                              {"mutants": 0, "genome": 0, "behaviour": 0, "predicted": 0.0, "draws": 0,
                               "champions": 0})
        c["mutants"] += int(r["mutants"])
        c["genome"] += int(r["genome_unchanged"])
        c["behaviour"] += int(r["behaviour_unchanged"])
        c["predicted"] += num(r["predicted_unchanged"])
        c["draws"] += int(r["draws"])
        c["champions"] += 1
    for c in pooled.values():
        c["predicted"] /= max(c["champions"], 1)
    return pooled


def signature_medians(run):
    """(encoding, intensity, subset) -> row of stats/signature_medians.csv (subset: all, changed)."""
    return {(r["encoding"], num(r["intensity"]), r["subset"]): r for r in run.signature_medians or []}


def pct(x):
    return "–" if x is None or math.isnan(x) else f"{100 * x:.0f} %"


def median_cell(row, name, scale=1.0, digits=2):
    """'median ± IQR' of column NAME_median of a signature_medians row (× scale)."""
    if not row or int(row["n"]) == 0:
        return "–"
    med, q1, q3 = (num(row[f"{name}_{part}"]) * scale + 0.0 for part in ("median", "q1", "q3"))
    return f"{med:.{digits}f} ± {abs(q3 - q1):.{digits}f}"


def unchanged_section(run):
    """Per encoding and intensity: how many mutants are their champion again, predicted beside
    measured, and the signature medians over all mutants and over the changed ones."""
    pooled = unchanged_by_encoding(run)
    medians = signature_medians(run)
    if not pooled:
        return missing("results/stats/unchanged_mutants.csv is absent (the signature stage did not run).")
    rows = []
    for (e, k) in sorted(pooled, key=lambda key: (ordered([x[0] for x in pooled]).index(key[0]), key[1])):
        c = pooled[(e, k)]
        every, changed = medians.get((e, k, "all")), medians.get((e, k, "changed"))
        paper = PAPER_SIGNATURE.get(e) if k == 1.0 else None
        paper_f2 = (paper[1] if paper else PAPER_F2_LOW_INTENSITY.get(e) if k == 0.25 else None)
        rows.append([label(e), format(k, "g"), c["mutants"],
                     pct(c["genome"] / c["mutants"]) if c["mutants"] else "–", pct(c["predicted"]),
                     pct(c["behaviour"] / c["mutants"]) if c["mutants"] else "–",
                     f"{c['draws'] / c['mutants']:.2f}" if c["mutants"] else "–",
                     median_cell(every, "f1", -100.0, 1), median_cell(changed, "f1", -100.0, 1),
                     f"{paper[0]} %" if paper else "",
                     median_cell(every, "f2"), median_cell(changed, "f2"),
                     f"{paper_f2:.2f}" if paper_f2 is not None else ""])
    return ("<h3>Unchanged mutants (clones of their champion)</h3>\n"
            "<p>A mutant is <i>unchanged</i> when one call of the mutation operator left its genome "
            "byte-identical to the champion's (the identity exact evaluation reuse uses); it then walks like "
            "the champion, so f<sub>1</sub> = f<sub>2</sub> = 0 and it pulls every median towards 0. "
            "<i>Predicted</i> is the closed-form chance that one call changes nothing "
            "(master/hexapod/unchanged_probability.h), averaged over the champions; <i>same walk</i> counts "
            "mutants whose gait and displacement equal the champion's (genome-equal ones and those whose "
            "change did not reach the walk); <i>calls</i> is the mean number of operator calls per mutant "
            "(1 unless signature.unchanged_mutants is REDRAW). Medians ± IQR pooled over replicates; "
            "<i>changed</i>: the mutants whose genome differs. The paper's values: its medians at k = 1 "
            "(docs/protocol.md §9) and its low-intensity gait diversity for ANN and SUPG.</p>\n" +
            table(["Encoding", "k", "Mutants", "Genome = champion", "Predicted", "Same walk", "Calls",
                   "Decrement −100·f<sub>1</sub>, all", "… changed", "Paper",
                   "Gait diversity f<sub>2</sub>, all", "… changed", "Paper"], rows))


def genome_size_rows(run):
    """encoding -> replicate -> [(generation, champion neurons, champion connections, population
    median neurons, median connections)] from evolution.csv; None when the table is absent."""
    if run.evolution is None:
        run.evolution = run.read_table("evolution.csv", ["champion_cppn_neurons", "champion_cppn_connections",
                                                         "median_cppn_neurons", "median_cppn_connections"])
    if run.evolution is None:
        return None
    by = {}
    for r in run.evolution:
        by.setdefault(r["encoding"], {}).setdefault(int(r["replicate"]), []).append(
            (int(r["generation"]), num(r["champion_cppn_neurons"]), num(r["champion_cppn_connections"]),
             num(r["median_cppn_neurons"]), num(r["median_cppn_connections"])))
    return by


def draw_genome_size(run, encoding):
    by = (genome_size_rows(run) or {}).get(encoding)
    if not by:
        return f"no {encoding} rows in results/evolution.csv"
    fig, axes = plt.subplots(1, 2, figsize=(8.4, 2.9), squeeze=False)
    for ax, (champion, population, what) in zip(axes[0], [(1, 3, "neurons"), (2, 4, "connections")]):
        for i, (replicate, rows) in enumerate(sorted(by.items())):
            data = np.array(sorted(rows))
            ax.plot(data[:, 0], data[:, champion], color=COLOR.get(encoding, "k"), linewidth=1.2,
                    label="champion" if i == 0 else None)
            ax.plot(data[:, 0], data[:, population], color=COLOR.get(encoding, "k"), linewidth=0.8,
                    linestyle=":", label="population median" if i == 0 else None)
        ax.set_xlabel("generation")
        ax.set_ylabel(f"CPPN {what}")
        ax.yaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
        ax.grid(alpha=0.3)
    axes[0][0].legend(frameon=False, fontsize=8)
    fig.suptitle(f"{label(encoding)}: CPPN size over evolution (one line per replicate)", fontsize=9)
    fig.tight_layout()
    return fig


def genome_size_section(run, figs):
    """One figure per CPPN encoding, and the champions' sizes beside the predicted unchanged share."""
    by = genome_size_rows(run)
    if by is None:
        return missing("results/evolution.csv is absent (evolution did not run).")
    out = ["<h3>Genome size over evolution</h3>\n<p>Neurons (inputs and outputs included, as nn2's "
           "<code>get_nb_neurons</code>, which the authors' fitness recorded as <code>cppn_nodes</code>) and "
           "connections of each generation's champion and the population's median. A larger CPPN has more "
           "genes a mutation can touch, so fewer of its mutants are left unchanged. Direct genomes are a "
           "fixed 23 genes (recorded as 0 here).</p>\n"]
    for e in ordered(list(by)):
        if all(r[1] == 0 for rows in by[e].values() for r in rows):
            continue  # Direct: no CPPN
        out.append(figs.embed(f"fig-genome-size-{e}", f"{label(e)}: CPPN neurons and connections of the "
                              "champion (solid) and the population median (dotted) per generation.",
                              lambda e=e: draw_genome_size(run, e)))
    if run.champions and "cppn_neurons" in run.champions[0]:
        pooled = unchanged_by_encoding(run)
        rows = []
        for c in sorted(run.champions, key=lambda r: (ordered([x["encoding"] for x in run.champions]).index(
                r["encoding"]), int(r["replicate"]))):
            predicted = [f"{pct(num(u['predicted_unchanged']))} (k = {format(num(u['intensity']), 'g')})"
                         for u in run.unchanged or []
                         if u["encoding"] == c["encoding"] and u["replicate"] == c["replicate"]]
            rows.append([label(c["encoding"]), c["replicate"], c["cppn_neurons"], c["cppn_connections"],
                         ", ".join(predicted) or "–"])
        out.append("<p>The champions' sizes and the predicted unchanged share of their signature mutants.</p>\n" +
                   table(["Encoding", "Replicate", "CPPN neurons", "CPPN connections",
                          "Predicted unchanged"], rows))
    return "".join(out)


# ---------------------------------------------------------------------------------------------
# The answer first: this run against the paper, per encoding, with one sentence of reading per part


def kruskal_p(run, quantity):
    for r in run.kruskal or []:
        if r["quantity"] == quantity:
            return num(r["p_value"])
    return float("nan")


def significance(run, quantity):
    """'Kruskal–Wallis p = …' or 'not significant at n = …'."""
    p = kruskal_p(run, quantity)
    ns = sorted({int(run.median[(q, e)]["n"]) for (q, e) in run.median if q == quantity})
    n = "–".join(str(x) for x in ns) if ns else "?"
    if math.isnan(p):
        return f"no test (n = {n} per encoding)"
    if p < 0.05:
        return f"differences across encodings are significant (Kruskal–Wallis p = {fmt_p(p)}, n = {n})"
    return f"not significant at n = {n} (Kruskal–Wallis p = {fmt_p(p)})"


def extreme(run, quantity, encodings, highest=True):
    values = [(num(run.median[(quantity, e)]["median"]), e) for e in encodings if (quantity, e) in run.median]
    values = [v for v in values if not math.isnan(v[0])]
    if not values:
        return None
    return (max if highest else min)(values)


def decrement(f1_text):
    """Performance decrement in % from an f1 cell (+ 0.0: a clone's f1 = 0 reads 0.0, not −0.0)."""
    return -100.0 * num(f1_text) + 0.0


def headline_cell(mine, paper, digits=2):
    text = "–" if mine is None or math.isnan(mine) else f"{mine:.{digits}f}"
    return text if paper is None else f"{text} <span class=\"paper\">({paper})</span>"


def headline_section(run):
    """The first screen: per encoding, this run beside the paper (in brackets), then one plain
    sentence of reading per part."""
    encodings = ordered({e for (q, e) in run.median} | set(PAPER_ENCODINGS)) if run.median else ordered(PAPER_ENCODINGS)
    pooled, medians = unchanged_by_encoding(run), signature_medians(run)
    scenarios = run.scenarios() or [1, 2, 3]
    rows = []
    for e in encodings:
        disp = median_iqr(run, "final_displacement", e)
        paper_disp = PAPER_FINAL_DISPLACEMENT.get(e)
        every, changed = medians.get((e, 1.0, "all")), medians.get((e, 1.0, "changed"))
        paper_sig = PAPER_SIGNATURE.get(e)
        c = pooled.get((e, 1.0))
        benefit = median_iqr(run, "beneficial_k1", e)
        freq = median_iqr(run, "gait_frequency_hz", e)
        row = [label(e),
               headline_cell(disp[0] if disp else None, f"{paper_disp[0]:.2f}" if paper_disp else None),
               headline_cell(decrement(every["f1_median"]) if every else None,
                             f"{paper_sig[0]}" if paper_sig else None, 1),
               headline_cell(decrement(changed["f1_median"]) if changed and int(changed["n"]) else None, None, 1),
               headline_cell(num(every["f2_median"]) if every else None, f"{paper_sig[1]:.2f}" if paper_sig else None),
               headline_cell(num(changed["f2_median"]) if changed and int(changed["n"]) else None, None),
               (f"{pct(c['genome'] / c['mutants'])} <span class=\"paper\">(predicted {pct(c['predicted'])})</span>"
                if c and c["mutants"] else "–"),
               headline_cell(100 * benefit[0] if benefit else None, None, 0) + (" %" if benefit else "")]
        for s in scenarios:
            g = median_iqr(run, f"generations_to_85_scenario{s}", e)
            paper_g = PAPER_SUPG_RECOVERY.get(s) if e == "supg" else None
            row.append(headline_cell(g[0] if g else None, fmt(paper_g, 5) if paper_g else None, 0))
        paper_f = PAPER_GAIT_FREQUENCY.get(e, "")
        row.append(headline_cell(freq[0] if freq else None, paper_f.split(" (")[0] if paper_f else None))
        rows.append(row)
    headers = (["Encoding", "Final displacement (m)", "Decrement % all", "… changed", "Gait diversity f<sub>2</sub> all",
                "… changed", "Clones (k = 1)", "Beneficial (k = 1)"] +
               [f"Gen. to 85 %, scen. {s}" for s in scenarios] + ["Gait freq. (Hz)"])
    return ("<p>This run's medians per encoding, the paper's in brackets (Tarapore &amp; Mouret 2015; "
            "docs/protocol.md §9). Signature at k = 1 over all mutants and over the changed ones (genome "
            "differs from the champion's); clones: mutants whose genome is the champion's, beside the "
            "share the closed form predicts. Details and tests in the sections below.</p>\n" +
            table(headers, rows, "headline") + headline_readings(run, encodings, pooled, medians, scenarios))


def headline_readings(run, encodings, pooled, medians, scenarios):
    """One plain sentence per part of the headline table."""
    out = []
    best = extreme(run, "final_displacement", encodings)
    if best:
        out.append(f"<b>Final displacement</b>: {label(best[1])} walks furthest ({best[0]:.2f} m); "
                   f"{significance(run, 'final_displacement')}.")
    changed_f2 = [(num(medians[(e, 1.0, 'changed')]["f2_median"]), e) for e in encodings
                  if (e, 1.0, "changed") in medians and int(medians[(e, 1.0, "changed")]["n"])]
    all_f2 = [(num(medians[(e, 1.0, 'all')]["f2_median"]), e) for e in encodings if (e, 1.0, "all") in medians]
    if all_f2:
        top_all, top_changed = max(all_f2), max(changed_f2) if changed_f2 else None
        out.append(f"<b>Signature</b>: the most diverse gaits at k = 1 are {label(top_all[1])}'s "
                   f"(f<sub>2</sub> {top_all[0]:.2f} over all mutants" +
                   (f"; among the changed, {label(top_changed[1])}'s {top_changed[0]:.2f})" if top_changed else ")") +
                   "; clones sit at f<sub>1</sub> = f<sub>2</sub> = 0 and pull the all-mutant medians down.")
    shares = {k: max(((pooled[(e, k)]["genome"] / pooled[(e, k)]["mutants"], pooled[(e, k)]["predicted"], e)
                      for e in encodings if (e, k) in pooled and pooled[(e, k)]["mutants"]), default=None)
              for k in (1.0, 0.25)}
    if shares[1.0]:
        share, predicted, e = shares[1.0]
        low = shares[0.25]
        out.append(f"<b>Clones</b>: at k = 1 up to {pct(share)} of an encoding's mutants are its champion again "
                   f"({label(e)}; the closed form predicts {pct(predicted)})" +
                   (f", at k = 0.25 up to {pct(low[0])} ({label(low[2])}, predicted {pct(low[1])})" if low else "") +
                   "; above 50 % the all-mutant medians are 0 whatever the changed mutants do, so the paper's "
                   "medians near 1 for ANN and SUPG imply few clones.")
    best = extreme(run, "beneficial_k1", encodings)
    if best:
        out.append(f"<b>Beneficial mutations</b>: {label(best[1])} has the largest share ({100 * best[0]:.0f} %); "
                   f"{significance(run, 'beneficial_k1')}.")
    for s in scenarios:
        fastest = extreme(run, f"generations_to_85_scenario{s}", encodings, highest=False)
        if fastest:
            out.append(f"<b>Recovery, scenario {s}</b>: {label(fastest[1])} recovers fastest "
                       f"({fastest[0]:.0f} generations to 85 %); {significance(run, f'generations_to_85_scenario{s}')}.")
    best = extreme(run, "gait_frequency_hz", encodings)
    if best:
        out.append(f"<b>Gait frequency</b>: {label(best[1])} steps fastest ({best[0]:.2f} Hz); "
                   f"{significance(run, 'gait_frequency_hz')}.")
    return "<ul class=\"readings\">" + "".join(f"<li>{sentence}</li>" for sentence in out) + "</ul>\n"


def paper_comparison_section(run):
    """The paper's headline numbers beside this run, with agreement marks (was the report's section 2)."""
    rows = []
    for e in ordered(PAPER_ENCODINGS):
        paper = PAPER_FINAL_DISPLACEMENT[e]
        mine = median_iqr(run, "final_displacement", e)
        rows.append(["Final forward displacement (m), median ± IQR", label(e),
                     f"{paper[0]:.2f} ± {paper[1]:.2f}",
                     f"{mine[0]:.2f} ± {mine[1]:.2f}" if mine else "–",
                     agreement(paper[0], mine)])
    for e in ordered(PAPER_ENCODINGS):
        decrement, diversity = PAPER_SIGNATURE[e]
        f1 = median_iqr(run, "signature_f1_k1", e, scale=-100.0)
        f2 = median_iqr(run, "signature_f2_k1", e)
        mine = (f"{f1[0]:.1f} %, {f2[0]:.2f}" if f1 and f2 else "–")
        ok = (agreement(decrement, f1) + " / " + agreement(diversity, f2)) if f1 and f2 else "–"
        rows.append(["Median signature (performance decrement, gait diversity), k = 1",
                     label(e), f"{decrement} %, {diversity:.2f}", mine, ok])
    for s, paper in PAPER_SUPG_RECOVERY.items():
        mine = median_iqr(run, f"generations_to_85_scenario{s}", "supg")
        rows.append([f"SUPG generations to recover 85 %, scenario {s} (median)", "SUPG",
                     fmt(paper, 5), fmt(mine[0], 5) + f" (IQR {fmt(mine[1], 4)})" if mine else "–",
                     agreement(paper, mine)])
    return ("<p>The paper's headline numbers (Tarapore &amp; Mouret 2015, results and abstract) beside this "
            "run's. “✓” marks a paper median inside this run's interquartile range. The median "
            "signature is the median over all pooled mutants at intensity 1 (decrement = "
            "−100·f<sub>1</sub>).</p>\n" +
            table(["Quantity", "Encoding", "Paper", "This run", "Agreement"], rows, "agreement"))


def config_section(run):
    """The verbatim config, collapsed: it is there to check a run against, not to read first."""
    if run.config is None:
        return missing("config.textproto is absent from the run directory.")
    return ("<details class=\"config\"><summary>Configuration (config.textproto, verbatim; "
            f"{len(run.config.splitlines())} lines)</summary>\n<pre>" + esc(run.config) + "</pre></details>\n")


def scale_section(run):
    out = []
    if run.scale:
        rows = []
        total = 0.0
        for r in run.scale:
            gens = (r["last_generation_min"] if r["last_generation_min"] == r["last_generation_max"]
                    else f"{r['last_generation_min']}–{r['last_generation_max']}")
            total += num(r["evaluations"])
            rows.append([label(r["encoding"]), r["replicates"], gens, f"{num(r['evaluations']):,.0f}"])
        rows.append(["<b>all</b>", "", "", f"<b>{total:,.0f}</b>"])
        out.append("<h3>Scale (from evolution.csv)</h3>\n" +
                   table(["Encoding", "Replicates", "Last generation", "Evolution evaluations"], rows))
    else:
        out.append(missing("results/stats/scale.csv is absent (evolution did not run)."))
    if run.beneficial:
        counts = {}
        for r in run.beneficial:
            key = (r["encoding"], num(r["intensity"]))
            c = counts.setdefault(key, [0, 0, 0])
            c[0] += 1
            c[1] += int(r["mutants"])
            c[2] += int(r["dead"])
        rows = [[label(e), format(k, "g"), c[0], c[1], c[2]]
                for (e, k), c in sorted(counts.items(),
                                        key=lambda kv: (ordered([x[0] for x in counts]).index(kv[0][0]), kv[0][1]))]
        out.append("<h3>Signature mutants (from signature.csv)</h3>\n" +
                   table(["Encoding", "Intensity k", "Champions", "Mutants", "Dead mutants"], rows))
    return "".join(out)


def medians_section(run):
    if not run.medians:
        return missing("results/stats/medians.csv is absent (no stage has results).")
    rows = [[esc(r["quantity"]), label(r["encoding"]), r["n"], fmt(num(r["median"]), 4),
             fmt(num(r["q1"]), 4), fmt(num(r["q3"]), 4), fmt(num(r["iqr"]), 4)]
            for r in run.medians]
    return table(["Quantity", "Encoding", "n", "Median", "Q1", "Q3", "IQR"], rows)


def kruskal_section(run):
    if not run.kruskal:
        return missing("results/stats/kruskal_wallis.csv is absent.")
    rows = [[esc(r["quantity"]), fmt(num(r["H"]), 4), r["df"], fmt_p(num(r["p_value"]))]
            for r in run.kruskal]
    return table(["Quantity", "H", "d.f.", "p"], rows)


# The paper's gait frequencies (median ± IQR over 20 replicates, each averaged over 18 servos);
# the CPG-based encodings oscillate at their fixed 1 Hz.
# The paper calls the CPG's frequency fixed at 1 Hz; the authors' code integrates 0.02 s per 15 ms call.


def gait_frequency_section(run):
    """Median ± IQR of the champions' gait frequency per encoding (stats/medians.csv), beside the paper's."""
    encodings = ordered({e for (q, e) in run.median if q == "gait_frequency_hz"})
    if not encodings:
        return missing("No gait frequencies: results/gait_frequency.csv is absent.")

    def cell(quantity, e):
        if (quantity, e) not in run.median:
            return "—"
        median, iqr = median_iqr(run, quantity, e)[:2]
        return f"{fmt(median)} ± {fmt(iqr)}"

    rows = []
    for e in encodings:
        rows.append([label(e), run.median[("gait_frequency_hz", e)]["n"], cell("gait_frequency_hz", e),
                     cell("gait_frequency_max_hz", e), cell("gait_frequency_dft_hz", e),
                     PAPER_GAIT_FREQUENCY.get(e, "—")])
    return ("<h3>Gait frequency (Hz)</h3>\n<p>Per joint target signal of the champion, the number of local "
            "maxima (descending onsets) per second, counted as the authors' <code>servo_frequency()</code> "
            "counts them, averaged over the 18 servos as the paper states; beside it the maximum of that count "
            "over the servos (what <code>servo_frequency()</code> returns) and the dominant DFT frequency averaged "
            "over the servos. Median ± IQR over replicates.</p>\n"
            + table(["Encoding", "n", "Count, mean", "Count, max", "DFT, mean", "Paper"], rows)
            + kruskal_line(run, "gait_frequency_hz"))


def tools_line():
    versions = [f"Python {platform.python_version()}"]
    versions.append(f"numpy {np.__version__}" if np is not None else "numpy not available")
    versions.append(f"matplotlib {matplotlib.__version__}" if matplotlib is not None
                    else "matplotlib not available")
    return ("<p class=\"tools\">Made by master/report/make_report.py (" + esc(", ".join(versions)) +
            ") from the statistics of evosig::analysis::WriteStatistics (C++: rank tests with "
            "Boost.Math distributions, Gaussian KDE with Eigen).</p>\n")


REPLAY_CSS = """
#replays { display: flex; flex-wrap: wrap; gap: 1em; }
.replay { border: 1px solid #ccc; padding: .5em; width: 700px; }
.replay h4 { margin: 0 0 .3em; }
.replay-body { display: flex; gap: .8em; }
.replay-canvas { background: #dde6ee; width: 480px; height: 300px; }
.replay-side { font-size: .85em; }
.replay-numbers dt { color: #666; } .replay-numbers dd { margin: 0 0 .4em; font-weight: bold; }
.replay-controls { display: flex; align-items: center; gap: .6em; margin: .3em 0; font-size: .85em; }
.replay-scrub { width: 260px; }
.replay-gait { display: block; width: 480px; height: 78px; }
"""

CSS = """
body { font-family: sans-serif; max-width: 1150px; margin: 2em auto; color: #222; }
h1 { font-size: 1.6em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: .2em; margin-top: 2em; }
table { border-collapse: collapse; margin: .6em 0 1.2em; font-size: .86em; }
th, td { border: 1px solid #ccc; padding: .25em .6em; text-align: right; }
th { background: #f2f2f2; } td:first-child, th:first-child { text-align: left; }
table.agreement td:nth-child(2) { text-align: left; }
table.headline .paper { color: #777; font-size: .9em; }
ul.readings { font-size: .92em; } details.config summary { cursor: pointer; font-weight: bold; }
pre { background: #f7f7f7; padding: .8em; overflow-x: auto; font-size: .85em; }
figure { margin: 1em 0; } figure img { max-width: 100%; }
figcaption { font-size: .85em; color: #555; }
.missing { background: #fff4e0; border-left: 4px solid #f0a030; padding: .4em .8em; }
.banner { background: #fde8e8; border-left: 4px solid #d04040; padding: .6em 1em; }
.partial { background: #e8f0fd; border-left: 4px solid #4070d0; padding: .6em 1em; }
.ok { color: #217a21; } .off { color: #b03030; } .tools { font-size: .85em; color: #555; }
"""


def replay_section(run, traces_dir):
    if FIGURES_ERROR:
        return missing(f"3-D replays skipped: {FIGURES_ERROR}")
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import replays
    def order(encoding):  # the registry's order, then any other
        return ENCODINGS.index(encoding) if encoding in ENCODINGS else len(ENCODINGS)

    text, _ = replays.section(run.config, traces_dir, order, label,
                              {s: name.split(": ", 1)[-1] for s, name in SCENARIO.items()})
    return text


def page_head(run, partial):
    """The page's head, title, banners (surrogate, partial, figures skipped) and tools line."""
    name = esc(os.path.basename(os.path.abspath(run.dir)))
    parts = ["<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">",
             f"<title>{surrogate_title(f'evosig report: {name}', run.surrogate)}</title>",
             f"<style>{CSS}{REPLAY_CSS}</style></head><body>\n",
             f"<h1>{surrogate_title(f'Evolvability signatures — run {name}', run.surrogate)}</h1>\n",
             surrogate_banner() if run.surrogate else "",
             tools_line()]
    if partial:
        parts.append(f'<p class="partial"><b>Partial report</b>: the run has not finished ({esc(partial)}). '
                     f'Every table and figure below is from the rows written so far; rerun '
                     f'<code>evosig-master report</code> when it has.</p>\n')
    if FIGURES_ERROR:
        parts.append(f'<p class="banner"><b>Figures skipped</b>: numpy/matplotlib could not be '
                     f'imported ({esc(FIGURES_ERROR)}). Every table below is complete; install '
                     f'python3-matplotlib and rerun <code>evosig-master report</code> for the '
                     f'figures.</p>\n')
    return parts


def performance_section(run, figs):
    return [figs.embed("fig-performance-timeline",
                       "Performance timeline: median champion forward displacement per "
                       "generation (band: interquartile range).",
                       lambda: draw_performance_timeline(run)),
            figs.embed("fig-final-performance",
                       "Final performance: champion forward displacement at the last "
                       "generation, one point per replicate.",
                       lambda: draw_samples_box(run, "final_displacement",
                                                "forward displacement (m)", "evolution")),
            kruskal_line(run, "final_displacement"),
            pairwise_section(run, "s1_final_performance", "Table S1 — final performance")]


def signature_section(run, figs):
    return [unchanged_section(run),
            genome_size_section(run, figs),
            figs.embed("fig-signature-density",
                       "Evolvability signature per encoding (intensity 1): Gaussian kernel "
                       "density of the pooled mutants (f2, f1), Scott's bandwidth, 100 × 100 "
                       "grid; f1 clipped to the plot range so lethal mutants sit at the "
                       "bottom edge; + = median; dotted line f1 = −1 (lethal below).",
                       lambda: draw_signature_density(run)),
            figs.embed("fig-beneficial",
                       "Beneficial mutations (f1 > −1 and f2 > 0.5) per replicate, "
                       "intensity 1.",
                       lambda: draw_samples_box(run, "beneficial_k1",
                                                "proportion of mutants", "signature")),
            kruskal_line(run, "beneficial_k1"),
            pairwise_section(run, "s2_beneficial_mutations",
                             "Table S2 — beneficial mutations (f1 > −1, f2 > 0.5)"),
            figs.embed("fig-beneficial-strict",
                       "Highly beneficial mutations (f1 > −0.5 and f2 > 0.5) per "
                       "replicate, intensity 1.",
                       lambda: draw_samples_box(run, "beneficial_strict_k1",
                                                "proportion of mutants", "signature")),
            kruskal_line(run, "beneficial_strict_k1"),
            pairwise_section(run, "s2_beneficial_mutations_strict",
                             "Table S2 (strict) — highly beneficial mutations (f1 > −0.5, "
                             "f2 > 0.5)"),
            figs.embed("fig-signature-intensities",
                       "Signature contours at each mutation intensity: the contour encloses "
                       "the grid cells holding at least 0.025 % of the mutants each.",
                       lambda: draw_signature_intensities(run))]


def recovery_section(run, figs):
    parts = [figs.embed("fig-recovery-timeline",
                        "Recovery timeline: median proportion of the intact displacement per "
                        "generation after damage (band: IQR; dotted: 85 %).",
                        lambda: draw_recovery_timeline(run)),
             figs.embed("fig-recovery-proportion",
                        "Proportion of the intact performance recovered at the last "
                        "generation, per replicate.",
                        lambda: draw_recovery_boxes(run, "final_proportion_scenario",
                                                    "recovered proportion")),
             figs.embed("fig-recovery-generations",
                        "Generations to recover 85 % of the intact performance (G_d when never "
                        "reached), per replicate.",
                        lambda: draw_recovery_boxes(run, "generations_to_85_scenario",
                                                    "generations to 85 %"))]
    for s in run.scenarios() or [1, 2, 3]:
        parts.append(kruskal_line(run, f"generations_to_85_scenario{s}"))
        if s in SUPPLEMENT_TABLE:
            parts.append(pairwise_section(run, f"s{s + 2}_recovery_scenario{s}",
                                          f"Table {SUPPLEMENT_TABLE[s]} — generations "
                                          f"to recover 85 %, {SCENARIO[s].lower()}"))
    return parts


def gaits_section(run, figs):
    return [figs.embed("fig-champion-gaits",
                       "Contact diagrams of the champions (first replicate of each "
                       "encoding): legs × control steps, black = foot on the ground.",
                       lambda: draw_champion_gaits(run)),
            gait_frequency_section(run)]


def statistics_section(run):
    return ["<h3>Kruskal–Wallis tests across encodings</h3>\n", kruskal_section(run),
            "<h3>Medians ± IQR of every reported quantity</h3>\n"
            "<p>Quantiles by linear interpolation (numpy's default). signature_* are pooled "
            "over all mutants; replicate_median_* are per-replicate medians.</p>\n",
            medians_section(run)]


def build(run, out_dir, traces_dir=None, partial=None):
    """The whole page: the head, then the sections in the paper's order of reading."""
    figs = Figures(out_dir, run.surrogate)
    sections = [
        ("1. This run against the paper", lambda: [headline_section(run)]),
        ("2. The paper's headline numbers beside this run", lambda: [paper_comparison_section(run)]),
        ("3. Experiment", lambda: [scale_section(run)]),
        ("4. Performance", lambda: performance_section(run, figs)),
        ("5. Evolvability signatures", lambda: signature_section(run, figs)),
        ("6. Damage recovery", lambda: recovery_section(run, figs)),
        ("7. Gaits of the champions", lambda: gaits_section(run, figs)),
        ("8. The champions walking (3-D replays)", lambda: [replay_section(run, traces_dir)]),
        ("9. All statistics", lambda: statistics_section(run)),
        ("10. Configuration", lambda: [config_section(run)]),
    ]
    parts = page_head(run, partial)
    for title, section in sections:
        parts.append(f"<h2>{title}</h2>\n")
        parts.extend(section())
    parts.append("</body></html>\n")
    return "".join(parts)


def parse_args(argv):
    """The command line (argparse exits 2 with its usage on a bad one)."""
    parser = argparse.ArgumentParser(prog="make_report.py", description="The HTML report of an evosig run.")
    parser.add_argument("run_dir", metavar="RUN_DIR", help="the run directory (its results/ and config.textproto)")
    parser.add_argument("--out", metavar="DIR", help="where index.html and figures/ go (default RUN_DIR/report)")
    parser.add_argument("--traces", metavar="DIR", help="the replays' trace CSVs")
    parser.add_argument("--partial", metavar="TEXT", help="the run has not finished: why (shown on the page)")
    args = parser.parse_args(argv[1:])
    if not os.path.isdir(args.run_dir):
        parser.error(f"no run directory {args.run_dir}")
    return args.run_dir, args.out or os.path.join(args.run_dir, "report"), args.traces, args.partial


def main(argv):
    run_dir, out_dir, traces_dir, partial = parse_args(argv)
    run = Run(run_dir)
    os.makedirs(out_dir, exist_ok=True)
    page = build(run, out_dir, traces_dir, partial)
    index = os.path.join(out_dir, "index.html")
    with open(index + ".tmp", "w", encoding="utf-8") as f:
        f.write(page)
    os.replace(index + ".tmp", index)
    if FIGURES_ERROR:
        print(f"make_report: figures skipped ({FIGURES_ERROR}); tables written to {index}",
              file=sys.stderr)
        return EXIT_WITHOUT_FIGURES
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
