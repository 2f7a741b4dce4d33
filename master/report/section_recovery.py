"""Section 6: damage recovery — timelines, recovered proportions, generations to 85 %, Tables S3–S5.
"""

from report_reading import SCENARIO, SUPPLEMENT_TABLE
from report_figures import draw_recovery_boxes, draw_recovery_timeline
from section_helpers import kruskal_line, pairwise_section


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
