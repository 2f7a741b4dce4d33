"""Section 2: the paper's headline numbers beside this run, with agreement marks.
"""

from report_reading import (
    PAPER_ENCODINGS, PAPER_FINAL_DISPLACEMENT, PAPER_SIGNATURE, PAPER_SUPG_RECOVERY, label, ordered,
)
from report_html import fmt, table
from section_helpers import agreement, median_iqr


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
