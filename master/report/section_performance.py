"""Section 4: performance over evolution and at its end, with Table S1.
"""

from report_figures import draw_performance_timeline, draw_samples_box
from section_helpers import kruskal_line, pairwise_section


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
