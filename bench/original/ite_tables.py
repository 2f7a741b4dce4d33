#!/usr/bin/python3
"""Trial-by-trial tables of the authors' Intelligent Trial & Error runs (resibots/ITE hexa_bomean.cpp, SIMU),
made from the files their program writes.

    /usr/bin/python3 bench/original/ite_tables.py RUNS_ROOT --out bench/original/ite_runs/original [--variant NAME]

RUNS_ROOT holds one directory per run, named mapM_legL (the map archiveM.dat, leg L removed), each with the
program's result directory (HOST_DATE_PID) inside and its stdout in log.txt. Read:
  transferts.dat     theirs (ITE's statTransferts.hpp): per trial "iteration : x0..x5 : map fitness : observation",
                     then the 36 controller values
  evosig_trials.dat  the measurement observer compiled into their program for this table (it reads only):
                     per trial the cell, the descriptor, map fitness, mu, sigma2 and UCB of the chosen point under
                     the model the choice was made with, the observation, the best observation so far, the
                     maximum of the posterior mean over the map after the trial and 0.9 times it, and the two
                     stopping criteria as the loop tests them before the next trial (1 = go on)
Both are checked to agree (same point, same observation) trial by trial.
Writes OUT/trials_VARIANT.csv (every trial of every run) and OUT/runs_VARIANT.csv (one row per run: trials,
the best observation and its cell, why it stopped).
"""
import argparse
import csv
import glob
import os
import re

TRIAL_COLUMNS = ["map", "removed_leg", "trial", "cell", "x0", "x1", "x2", "x3", "x4", "x5", "map_fitness", "mu",
                 "sigma2", "ucb", "observation", "best_observation", "max_mu_after", "stop_threshold",
                 "continue_iterations", "continue_max_predicted", "last"]


def transferts(path):
    out = []
    for line in open(path):
        if " : " not in line:
            continue
        it, point, fit, obs = [p.strip() for p in line.split(" : ")]
        out.append((int(it), [float(x) for x in point.split()], float(fit), float(obs)))
    return out


def one_run(run_dir):
    m = re.match(r"map(\d+)_leg(\d+)$", os.path.basename(run_dir.rstrip("/")))
    if not m:
        raise SystemExit("%s: the run directory must be named mapM_legL" % run_dir)
    res = [d for d in glob.glob(os.path.join(run_dir, "*")) if os.path.isfile(os.path.join(d, "evosig_trials.dat"))]
    if len(res) != 1:
        raise SystemExit("%s: expected one result directory with evosig_trials.dat, found %d" % (run_dir, len(res)))
    trials = [l.split() for l in open(os.path.join(res[0], "evosig_trials.dat")) if l.strip()]
    theirs = transferts(os.path.join(res[0], "transferts.dat"))
    if len(trials) != len(theirs):
        raise SystemExit("%s: %d trials in evosig_trials.dat, %d in transferts.dat" % (run_dir, len(trials), len(theirs)))
    rows = []
    for k, (f, t) in enumerate(zip(trials, theirs)):
        x = [float(v) for v in f[2:8]]
        if t[0] != k or any(abs(a - b) > 1e-5 for a, b in zip(x, t[1])) or abs(float(f[12]) - t[3]) > 1e-4 * max(1, abs(t[3])):
            raise SystemExit("%s trial %d: evosig_trials.dat and transferts.dat disagree" % (run_dir, k + 1))
        rows.append({"map": int(m.group(1)), "removed_leg": int(m.group(2)), "trial": int(f[0]), "cell": f[1],
                     "x0": f[2], "x1": f[3], "x2": f[4], "x3": f[5], "x4": f[6], "x5": f[7], "map_fitness": f[8],
                     "mu": f[9], "sigma2": f[10], "ucb": f[11], "observation": f[12], "best_observation": f[13],
                     "max_mu_after": f[14], "stop_threshold": f[15], "continue_iterations": f[16],
                     "continue_max_predicted": f[17], "last": int(k == len(trials) - 1)})
    last = rows[-1]
    # limbo chains the criteria in order (MaxIterations, then MaxPredictedValue) and stops at the first
    # false one; a build without the second still logs it, so the first one decides
    why = ("iterations" if last["continue_iterations"] == "0" else
           "max_predicted_value" if last["continue_max_predicted"] == "0" else "unknown")
    best = max(rows, key=lambda r: (float(r["observation"]), -r["trial"]))  # limbo: the first maximum
    summary = {"map": last["map"], "removed_leg": last["removed_leg"], "trials": len(rows),
               "best_observation": best["observation"], "best_cell": best["cell"], "best_trial": best["trial"],
               "stopped_by": why}
    return rows, summary


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("root")
    ap.add_argument("--out", required=True)
    ap.add_argument("--variant", default="nonoise")
    args = ap.parse_args()
    runs = sorted(glob.glob(os.path.join(args.root, "map*_leg*")),
                  key=lambda p: [int(v) for v in re.findall(r"\d+", os.path.basename(p))])
    os.makedirs(args.out, exist_ok=True)
    all_rows, sums = [], []
    for r in runs:
        rows, s = one_run(r)
        all_rows += rows
        sums.append(s)
    with open(os.path.join(args.out, "trials_%s.csv" % args.variant), "w", newline="") as fh:
        w = csv.DictWriter(fh, TRIAL_COLUMNS, lineterminator="\n")
        w.writeheader()
        w.writerows(all_rows)
    with open(os.path.join(args.out, "runs_%s.csv" % args.variant), "w", newline="") as fh:
        w = csv.DictWriter(fh, ["map", "removed_leg", "trials", "best_observation", "best_cell", "best_trial",
                                "stopped_by"], lineterminator="\n")
        w.writeheader()
        w.writerows(sums)
    print("%d runs, %d trials" % (len(sums), len(all_rows)))


if __name__ == "__main__":
    main()
