#!/usr/bin/env python3
"""The HTML report of an evosig run: make_report.py RUN_DIR -> RUN_DIR/report/index.html.

    make_report.py RUN_DIR [--out DIR] [--traces DIR] [--partial TEXT]

--out: where index.html and figures/ go (default RUN_DIR/report); --traces: the replays' trace CSVs
and results (written by `evosig-master report`; see replays.py); --partial: the run has not finished,
TEXT says how far it got (shown in a banner).

Reads only files the C++ side wrote: RUN_DIR/config.textproto and RUN_DIR/results/ (the stage
CSVs, and stats/, kde/ and beneficial.csv from evosig::analysis::WriteStatistics). One
self-contained page: figures are embedded as base64 PNG; every figure is also written as SVG to
RUN_DIR/report/figures/<figure id>.svg.

Tables use the standard library only; figures need numpy and matplotlib (Agg). If either cannot
be imported, every table is still written, the page says why the figures were skipped, and the
exit status is 3. Any missing input gives a note in its section, never a crash.
Exit status: 0 report complete, 3 report without figures, 2 bad usage.

The page is built from report_reading (inputs), report_html, report_figures, one module per
section (section_*.py; section_helpers.py holds the statistics cells they share) and replays (the
3-D players), all beside this script.
"""

import argparse
import os
import sys

from report_reading import Run
from report_figures import FIGURES_ERROR, Figures
from section_config import config_section
from section_experiment import scale_section
from section_gaits import gaits_section
from section_head import page_head
from section_headline import headline_section
from section_paper import paper_comparison_section
from section_performance import performance_section
from section_recovery import recovery_section
from section_replays import replay_section
from section_signature import signature_section
from section_statistics import statistics_section

EXIT_WITHOUT_FIGURES = 3


def build(run, out_dir, traces_dir=None, partial=None):
    """The whole page: the head, then the sections in the paper's order of reading."""
    figs = Figures(out_dir, run.surrogate)
    sections = [
        ("1. This run against the paper", lambda: [headline_section(run)]),
        ("2. The paper's headline numbers beside this run", lambda: [paper_comparison_section(run)]),
        ("3. Experiment", lambda: [scale_section(run)]),
        ("4. Performance", lambda: performance_section(run, figs)),
        ("5. Evolvability signatures", lambda: signature_section(run, figs)),
        ("6. Damage recovery", lambda: recovery_section(run, figs)),
        ("7. Gaits of the champions", lambda: gaits_section(run, figs)),
        ("8. The champions walking (3-D replays)", lambda: [replay_section(run, traces_dir)]),
        ("9. All statistics", lambda: statistics_section(run)),
        ("10. Configuration", lambda: [config_section(run)]),
    ]
    parts = page_head(run, partial)
    for title, section in sections:
        parts.append(f"<h2>{title}</h2>\n")
        parts.extend(section())
    parts.append("</body></html>\n")
    return "".join(parts)


def parse_args(argv):
    """The command line (argparse exits 2 with its usage on a bad one)."""
    parser = argparse.ArgumentParser(prog="make_report.py", description="The HTML report of an evosig run.")
    parser.add_argument("run_dir", metavar="RUN_DIR", help="the run directory (its results/ and config.textproto)")
    parser.add_argument("--out", metavar="DIR", help="where index.html and figures/ go (default RUN_DIR/report)")
    parser.add_argument("--traces", metavar="DIR", help="the replays' trace CSVs")
    parser.add_argument("--partial", metavar="TEXT", help="the run has not finished: why (shown on the page)")
    args = parser.parse_args(argv[1:])
    if not os.path.isdir(args.run_dir):
        parser.error(f"no run directory {args.run_dir}")
    return args.run_dir, args.out or os.path.join(args.run_dir, "report"), args.traces, args.partial


def main(argv):
    run_dir, out_dir, traces_dir, partial = parse_args(argv)
    run = Run(run_dir)
    os.makedirs(out_dir, exist_ok=True)
    page = build(run, out_dir, traces_dir, partial)
    index = os.path.join(out_dir, "index.html")
    with open(index + ".tmp", "w", encoding="utf-8") as f:
        f.write(page)
    os.replace(index + ".tmp", index)
    if FIGURES_ERROR:
        print(f"make_report: figures skipped ({FIGURES_ERROR}); tables written to {index}",
              file=sys.stderr)
        return EXIT_WITHOUT_FIGURES
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
