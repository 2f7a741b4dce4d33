"""Section 5: evolvability signatures — unchanged mutants, genome size, the densities, beneficial
mutations (Tables S2) and the contours at each intensity.
"""

from report_reading import PAPER_F2_LOW_INTENSITY, PAPER_SIGNATURE, genome_size_rows, label, num, ordered
from report_html import missing, table
from report_figures import (
    draw_genome_size, draw_samples_box, draw_signature_density, draw_signature_intensities,
)
from section_helpers import kruskal_line, pairwise_section, pct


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
