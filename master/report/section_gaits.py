"""Section 7: the champions' contact diagrams and gait frequencies.
"""

from report_reading import PAPER_GAIT_FREQUENCY, label, ordered
from report_html import fmt, missing, table
from report_figures import draw_champion_gaits
from section_helpers import kruskal_line, median_iqr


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


def gaits_section(run, figs):
    return [figs.embed("fig-champion-gaits",
                       "Contact diagrams of the champions (first replicate of each "
                       "encoding): legs × control steps, black = foot on the ground.",
                       lambda: draw_champion_gaits(run)),
            gait_frequency_section(run)]
