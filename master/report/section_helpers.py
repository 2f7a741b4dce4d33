"""Statistics cells the sections share: pairwise tables, Kruskal–Wallis lines and p-values, medians
with their IQR, agreement marks against the paper, the extreme encoding of a quantity.
"""

import math

from report_reading import label, num
from report_html import esc, fmt, fmt_p, missing, table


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


def kruskal_p(run, quantity):
    for r in run.kruskal or []:
        if r["quantity"] == quantity:
            return num(r["p_value"])
    return float("nan")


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


def pct(x):
    return "–" if x is None or math.isnan(x) else f"{100 * x:.0f} %"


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
