#!/usr/bin/python3
"""Compares two sets of MAP-Elites replicates generation by generation (two-sided Mann-Whitney U).

    /usr/bin/python3 bench/original/map_elites_compare.py DIR_A DIR_B [--every 10] [--metrics a,b,...] [--markdown OUT]
    /usr/bin/python3 bench/original/map_elites_compare.py --halves DIR     # one set split in two (a self-test)

A directory holds one CSV per replicate (seed*.csv; replicates.csv is skipped), in the columns written by
bench/original/map_elites_tables.py from the authors' programs (bench/original/map_elites_runs/): one row
per logged generation, column 'generation' first. The other side (evosig's MAP-Elites) is to write the same
columns; only the columns both sides have are compared. At every generation G (a multiple of --every)
that both sides logged, each metric is compared over the replicates that reached G; n says how many.
--halves splits DIR's replicates, in seed order, into the first and the second half: two samples of the
same program, which a correct comparison must not tell apart more often than its level says.
"""
import argparse
import csv
import glob
import os
import sys

import numpy as np
from scipy import stats

DEFAULT_METRICS = ["filled_cells", "max_fitness", "mean_fitness", "mean_centre_distance", "lethal_offspring",
                   "locality_share"]


def read_dir(directory):
    """{replicate name: {generation: {column: float}}}"""
    reps = {}
    paths = sorted(glob.glob(os.path.join(directory, "seed*.csv")),
                   key=lambda p: (len(os.path.basename(p)), os.path.basename(p)))
    for path in paths:
        rows = {}
        with open(path, newline="") as fh:
            for r in csv.DictReader(fh):
                g = int(r["generation"])
                rows[g] = {k: float(v) for k, v in r.items() if k != "generation" and v not in ("", None)}
        if rows:
            reps[os.path.splitext(os.path.basename(path))[0]] = rows
    if not reps:
        raise SystemExit("%s: no seed*.csv table" % directory)
    return reps


def compare(a, b, metrics, every):
    """Rows (generation, metric, median a, n a, median b, n b, U, p) for each generation both sides reached."""
    gens = sorted({g for r in a.values() for g in r} & {g for r in b.values() for g in r})
    out = []
    for g in gens:
        if g % every:
            continue
        for m in metrics:
            xa = [r[g][m] for r in a.values() if g in r and m in r[g]]
            xb = [r[g][m] for r in b.values() if g in r and m in r[g]]
            if not xa or not xb:
                continue
            if len(set(xa + xb)) == 1:
                u, p = len(xa) * len(xb) / 2.0, 1.0  # all equal: no evidence either way
            else:
                t = stats.mannwhitneyu(xa, xb, alternative="two-sided")
                u, p = float(t.statistic), float(t.pvalue)
            out.append((g, m, float(np.median(xa)), len(xa), float(np.median(xb)), len(xb), u, p))
    return out


def markdown(rows, names):
    lines = ["| generation | metric | %s (median, n) | %s (median, n) | Mann-Whitney U | p |" % names,
             "|---|---|---|---|---|---|"]
    for g, m, ma, na, mb, nb, u, p in rows:
        lines.append("| %d | %s | %.4g (%d) | %.4g (%d) | %.1f | %.3g |" % (g, m, ma, na, mb, nb, u, p))
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dirs", nargs="*", help="DIR_A DIR_B")
    ap.add_argument("--halves", metavar="DIR", help="compare the first half of DIR's replicates with the second")
    ap.add_argument("--every", type=int, default=10)
    ap.add_argument("--metrics", default=",".join(DEFAULT_METRICS))
    ap.add_argument("--markdown", metavar="OUT", help="also write the table to OUT")
    args = ap.parse_args()
    metrics = [m for m in args.metrics.split(",") if m]
    if args.halves:
        reps = read_dir(args.halves)
        names = list(reps)
        if len(names) < 2:
            raise SystemExit("%s: --halves needs at least two replicates, found %d" % (args.halves, len(names)))
        half = len(names) // 2
        a = {n: reps[n] for n in names[:half]}
        b = {n: reps[n] for n in names[half:]}
        labels = ("first half (%s)" % " ".join(a), "second half (%s)" % " ".join(b))
    elif len(args.dirs) == 2:
        a, b = read_dir(args.dirs[0]), read_dir(args.dirs[1])
        labels = (args.dirs[0], args.dirs[1])
    else:
        ap.error("give DIR_A DIR_B, or --halves DIR")
    shared = set.intersection(*[set(k) for side in (a, b) for r in side.values() for k in r.values()])
    missing = [m for m in metrics if m not in shared]
    if missing:
        print("not in both sides' tables, skipped: %s" % ", ".join(missing), file=sys.stderr)
    rows = compare(a, b, [m for m in metrics if m in shared], args.every)
    text = markdown(rows, labels)
    sys.stdout.write(text)
    if args.markdown:
        with open(args.markdown, "w") as fh:
            fh.write(text)
    low = sum(1 for r in rows if r[7] < 0.05)
    print("\n%d comparisons, %d with p < 0.05" % (len(rows), low))


if __name__ == "__main__":
    main()
