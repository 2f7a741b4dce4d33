"""The page's head: title, banners (surrogate, partial, figures skipped) and the tools line.
"""

import os
import platform

from report_html import CSS, REPLAY_CSS, esc, surrogate_banner, surrogate_title
from report_figures import FIGURES_ERROR, matplotlib, np


def tools_line():
    versions = [f"Python {platform.python_version()}"]
    versions.append(f"numpy {np.__version__}" if np is not None else "numpy not available")
    versions.append(f"matplotlib {matplotlib.__version__}" if matplotlib is not None
                    else "matplotlib not available")
    return ("<p class=\"tools\">Made by master/report/make_report.py (" + esc(", ".join(versions)) +
            ") from the statistics of evosig::analysis::WriteStatistics (C++: rank tests with "
            "Boost.Math distributions, Gaussian KDE with Eigen).</p>\n")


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
