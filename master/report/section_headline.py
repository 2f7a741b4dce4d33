"""Section 1, the answer first: this run against the paper per encoding, with one sentence of
reading per part.
"""

import math

from report_reading import (
    PAPER_ENCODINGS, PAPER_FINAL_DISPLACEMENT, PAPER_GAIT_FREQUENCY, PAPER_SIGNATURE,
    PAPER_SUPG_RECOVERY, label, num, ordered,
)
from report_html import fmt, table
from section_helpers import extreme, median_iqr, pct, significance
from section_signature import signature_medians, unchanged_by_encoding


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
