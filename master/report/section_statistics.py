"""Section 9: every statistic — Kruskal–Wallis tests and the medians ± IQR of every quantity.
"""

from report_reading import label, num
from report_html import esc, fmt, fmt_p, missing, table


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


def statistics_section(run):
    return ["<h3>Kruskal–Wallis tests across encodings</h3>\n", kruskal_section(run),
            "<h3>Medians ± IQR of every reported quantity</h3>\n"
            "<p>Quantiles by linear interpolation (numpy's default). signature_* are pooled "
            "over all mutants; replicate_median_* are per-replicate medians.</p>\n",
            medians_section(run)]
