"""Section 8: the champions and recovered individuals walking in 3-D (replays.py).
"""

import os
import sys

from report_reading import ENCODINGS, SCENARIO, label
from report_html import missing
from report_figures import FIGURES_ERROR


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
