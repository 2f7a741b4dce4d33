"""The report's sections, each a function of the run returning HTML: the headline against the paper,
the experiment, performance, signatures, recovery, gaits, replays, statistics, configuration.
"""

import math
import os
import platform
import sys

from report_reading import (
    ENCODINGS, PAPER_ENCODINGS, PAPER_F2_LOW_INTENSITY, PAPER_FINAL_DISPLACEMENT, PAPER_GAIT_FREQUENCY,
    PAPER_SIGNATURE, PAPER_SUPG_RECOVERY, SCENARIO, SUPPLEMENT_TABLE, genome_size_rows, label, num, ordered,
)
from report_html import CSS, REPLAY_CSS, esc, fmt, fmt_p, missing, surrogate_banner, surrogate_title, table
from report_figures import (
    FIGURES_ERROR, draw_champion_gaits, draw_genome_size, draw_performance_timeline, draw_recovery_boxes,
    draw_recovery_timeline, draw_samples_box, draw_signature_density, draw_signature_intensities,
    matplotlib, np,
)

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
