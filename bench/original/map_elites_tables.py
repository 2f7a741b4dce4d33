#!/usr/bin/python3
"""Per-10-generation tables of the authors' MAP-Elites runs (GECCO16's hexa_duty and supg_mapelite_text),
made from the files their programs write, one CSV per replicate.

    /usr/bin/python3 bench/original/map_elites_tables.py RUN_DIR... --out bench/original/map_elites_runs/original-PROGRAM

A RUN_DIR is one replicate: the working directory the program ran in (its result directory
HOST_DATE_PID inside, and log.txt with the program's stdout, where sferes2 prints 'seed: N'). Read:
  progress_archive.dat                gen, filled cells, mean fitness, max fitness (their max starts at 0,
                                      so it never reads below 0), mean distance to the cell centre
                                      [, servo frequency of the best: supg_mapelite_text]
  archive_<gen>.dat / archive<gen>.dat the elites: 6 descriptor values and the fitness per cell
  diff_fitness_diversity_<gen>.dat    per offspring of that generation's batch: (f_child - f_parent) / f_parent
                                      and the distance between the cells' integer indices, both -1 if dead
  lethalmutantscount.dat              gen, dead offspring of the batch
  progress_archive_actualperformance.dat  (supg_mapelite_text) gen, cells, mean and max displacement
Output columns (one row per logged generation g; their g counts from 0 after the first batch, so
evaluations = init + batch (g + 1)):
  generation, evaluations, filled_cells, max_fitness, mean_fitness (both from the archive file: the true
  max, even when negative), max_fitness_logged (their progress line), mean_centre_distance,
  offspring, lethal_offspring, same_cell_offspring (living, cell distance 0), locality_share
  (same-cell / offspring), locality_share_living (same-cell / living offspring),
  mean_cell_distance_living, and for supg_mapelite_text max_displacement, mean_displacement,
  best_servo_frequency.
Also writes OUT/replicates.csv: seed, result directory, last generation, finished (log.txt says 'fin').
"""
import argparse
import csv
import glob
import os
import re
import sys

INIT, BATCH = 200, 400  # both programs: 200 random genomes, then 200 pairs -> 400 offspring per generation

COLUMNS = ["generation", "evaluations", "filled_cells", "max_fitness", "mean_fitness", "max_fitness_logged",
           "mean_centre_distance", "offspring", "lethal_offspring", "same_cell_offspring", "locality_share",
           "locality_share_living", "mean_cell_distance_living"]
SUPG_COLUMNS = ["max_displacement", "mean_displacement", "best_servo_frequency"]


def rows_of(path, width):
    out = []
    if not os.path.exists(path):
        return out
    for line in open(path):
        f = line.split()
        if len(f) == width:
            out.append(f)
    return out


def archive_file(res, gen):
    for name in ("archive_%d.dat" % gen, "archive%d.dat" % gen):
        p = os.path.join(res, name)
        if os.path.exists(p):
            return p
    return None


def archive_fitness(path):
    """Fitness of every elite: supg_mapelite_text writes 'd0..d5  fitness' then '   offset' on the next line;
    hexa_duty writes 'd0..d5  covered_distance  36 controller values' on one line."""
    fits = []
    for line in open(path):
        f = line.split()
        if len(f) == 7 or len(f) == 43:
            fits.append(float(f[6]))
    return fits


def replicate(run_dir):
    res = [d for d in glob.glob(os.path.join(run_dir, "*")) if os.path.isfile(os.path.join(d, "progress_archive.dat"))]
    if len(res) != 1:
        raise SystemExit("%s: expected one result directory with progress_archive.dat, found %d" % (run_dir, len(res)))
    res = res[0]
    log = open(os.path.join(run_dir, "log.txt")).read() if os.path.exists(os.path.join(run_dir, "log.txt")) else ""
    m = re.search(r"^seed: (\d+)$", log, re.M)
    seed = m.group(1) if m else os.path.basename(run_dir.rstrip("/"))
    progress = {int(f[0]): f for f in rows_of(os.path.join(res, "progress_archive.dat"), 6)}
    supg = bool(progress)
    if not supg:
        progress = {int(f[0]): f for f in rows_of(os.path.join(res, "progress_archive.dat"), 5)}
    lethal = {int(f[0]): int(float(f[1])) for f in rows_of(os.path.join(res, "lethalmutantscount.dat"), 2)}
    actual = {int(f[0]): f for f in rows_of(os.path.join(res, "progress_archive_actualperformance.dat"), 4)}
    rows = []
    for g in sorted(progress):
        arch = archive_file(res, g)
        div = os.path.join(res, "diff_fitness_diversity_%d.dat" % g)
        if arch is None or not os.path.exists(div) or g not in lethal:
            continue  # a generation being written
        fits = archive_fitness(arch)
        p = progress[g]
        if len(fits) != int(p[1]):
            continue  # archive file incomplete
        cells = [float(f[1]) for f in rows_of(div, 2)]
        if len(cells) != BATCH:
            continue
        living = [c for c in cells if c >= 0]
        same = sum(1 for c in living if c == 0)
        row = {"generation": g, "evaluations": INIT + BATCH * (g + 1), "filled_cells": len(fits),
               "max_fitness": max(fits), "mean_fitness": sum(fits) / len(fits), "max_fitness_logged": float(p[3]),
               "mean_centre_distance": float(p[4]), "offspring": len(cells), "lethal_offspring": lethal[g],
               "same_cell_offspring": same, "locality_share": same / len(cells),
               "locality_share_living": same / len(living) if living else "",
               "mean_cell_distance_living": sum(living) / len(living) if living else ""}
        if BATCH - len(living) != lethal[g]:
            raise SystemExit("%s gen %d: %d dead rows in %s but %d in lethalmutantscount.dat" % (
                run_dir, g, BATCH - len(living), div, lethal[g]))
        if supg:
            a = actual.get(g)
            row.update({"max_displacement": float(a[3]) if a else "", "mean_displacement": float(a[2]) if a else "",
                        "best_servo_frequency": float(p[5])})
        rows.append(row)
    finished = bool(re.search(r"^fin$", log, re.M))
    return seed, os.path.basename(res), rows, supg, finished


def fmt(v):
    return ("%.9g" % v) if isinstance(v, float) else str(v)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="replicate directories (the program's working directories)")
    ap.add_argument("--out", required=True, help="output directory (one seedN.csv per replicate)")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    summary = []
    for run in args.runs:
        seed, res, rows, supg, finished = replicate(run)
        if not rows:
            print("%s: no complete logged generation yet" % run, file=sys.stderr)
            continue
        cols = COLUMNS + (SUPG_COLUMNS if supg else [])
        with open(os.path.join(args.out, "seed%s.csv" % seed), "w", newline="") as fh:
            w = csv.writer(fh, lineterminator="\n")
            w.writerow(cols)
            for r in rows:
                w.writerow([fmt(r[c]) for c in cols])
        summary.append((seed, res, rows[-1]["generation"], finished))
        print("seed %s: %d rows, last generation %d%s" % (seed, len(rows), rows[-1]["generation"],
                                                          "" if finished else " (still running or stopped)"))
    known = {}
    path = os.path.join(args.out, "replicates.csv")
    if os.path.exists(path):
        for r in csv.DictReader(open(path)):
            known[r["seed"]] = r
    for seed, res, last, finished in summary:
        known[seed] = {"seed": seed, "result_dir": res, "last_generation": last, "finished": int(finished)}
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, ["seed", "result_dir", "last_generation", "finished"], lineterminator="\n")
        w.writeheader()
        for seed in sorted(known, key=lambda s: int(s) if s.isdigit() else s):
            w.writerow(known[seed])


if __name__ == "__main__":
    main()
