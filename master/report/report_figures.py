"""The report's figures (matplotlib, Agg): each draw_* returns a figure or a string naming what is
missing; Figures embeds them as PNG and writes each as SVG. Without numpy/matplotlib FIGURES_ERROR
says why, and every figure becomes a note.
"""

import base64
import csv
import io
import os

from report_reading import COLOR, ENCODINGS, SCENARIO, genome_size_rows, label, num, ordered
from report_html import SURROGATE, esc, missing

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    # The SVGs' element ids from a fixed salt, not a random one: the same results draw the same bytes.
    matplotlib.rcParams["svg.hashsalt"] = "evosig"
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    FIGURES_ERROR = None
except Exception as error:  # ImportError, or a broken installation
    np = plt = matplotlib = None
    FIGURES_ERROR = f"{type(error).__name__}: {error}"
# The paper's Fig. 7: "contours encompass a 0.025 % or higher density of mutants" (per grid cell).
CONTOUR_CELL_MASS = 0.00025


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
