#!/usr/bin/python3
"""The three authors' CPG-f/b programs against evosig's one, from the archived replicates.

    /usr/bin/python3 bench/original/cpgfb_variants.py [--population 20] [--every 50]
        [--archive bench/original/evolution_runs] [--markdown table.md] [--plot docs/fidelity_evolution_cpgfb.png]

Reads bench/original/evolution_runs/{original-cpgfb,original-cpgfb-duty05,original-cpgfb-paper,
evosig-cpgfb}-popN/seed*.csv (written by evolution_compare.py, one run of it per --program archives
that program's finished replicates) and prints, at every --every-th generation, each program's median
best obj0 and champion displacement with its n and the two-sided Mann-Whitney p against evosig's.
The authors' programs: GECCO16's as it is (duty-factor output, nn2-DT's CONSTRAINED_SUPG), without the
duty factor (cpgfb-duty05), and also without CONSTRAINED_SUPG (cpgfb-paper: the paper's controller and
the 2015 operators, what evosig implements).
"""
import argparse
import os
import sys

import numpy as np
from scipy import stats

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from evolution_compare import ARCHIVE, archived, draw_timelines, new_figure, save_figure  # noqa: E402

PROGRAMS = (("cpgfb", "GECCO16 as it is"), ("cpgfb-duty05", "duty factor 0.5"),
            ("cpgfb-paper", "duty 0.5, nn2-2014 operators"))
METRICS = (("best_obj0", "best obj0"), ("champion_y", "champion (m)"))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--population", type=int, default=20)
    ap.add_argument("--every", type=int, default=50)
    ap.add_argument("--archive", default=ARCHIVE)
    ap.add_argument("--markdown", default=None)
    ap.add_argument("--plot", default=None)
    args = ap.parse_args()
    pop = "" if args.population == 100 else "-pop%d" % args.population
    evo = archived(args.archive, "evosig-cpgfb" + pop)
    authors = {p: archived(args.archive, "original-%s%s" % (p, pop)) for p, _ in PROGRAMS}
    if not evo or not any(authors.values()):
        raise SystemExit("nothing archived for population %d in %s" % (args.population, args.archive))
    header = "| generation | metric | evosig (median, n) | " + " | ".join(
        "authors: %s (median, n, p)" % label for _, label in PROGRAMS) + " |"
    lines = [header, "|" + "---|" * (3 + len(PROGRAMS))]
    last = max(max(r) for r in evo.values())
    for g in sorted({1} | set(range(args.every, last + 1, args.every))):
        for key, label in METRICS:
            b = [r[g][key] for r in evo.values() if g in r and key in r[g]]
            cells = ["%.2f (%d)" % (np.median(b), len(b)) if b else "-"]
            for p, _ in PROGRAMS:
                a = [r[g][key] for r in authors[p].values() if g in r and key in r[g]]
                if a and b:
                    cells.append("%.2f (%d, %.2g)" % (np.median(a), len(a),
                                                     stats.mannwhitneyu(a, b, alternative="two-sided").pvalue))
                else:
                    cells.append("-")
            lines.append("| %d | %s | %s |" % (g, label, " | ".join(cells)))
    text = "\n".join(lines)
    print(text)
    if args.markdown:
        open(args.markdown, "w").write(text + "\n")
    if args.plot:
        fig, axes = new_figure(2, (12, 4))
        colours = {"cpgfb": "tab:red", "cpgfb-duty05": "tab:orange", "cpgfb-paper": "tab:purple"}
        series = [(evo, "tab:blue", "evosig")] + [(authors[p], colours[p], "authors: " + l) for p, l in PROGRAMS]
        for ax, (key, label) in zip(axes, METRICS):
            draw_timelines(ax, series, key)
            ax.set_title("CPG-f/b, population %d: %s" % (args.population, label))
        save_figure(fig, axes, args.plot)


if __name__ == "__main__":
    sys.exit(main())
