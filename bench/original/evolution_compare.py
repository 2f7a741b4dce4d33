#!/usr/bin/python3
"""The evolution oracle's comparison: the authors' hexa_supg_hyperneat against evosig, per generation.

    /usr/bin/python3 bench/original/evolution_compare.py [--out /work/oracle-runs] [--every 50]
        [--plot timeline.png] [--markdown table.md] [--proto-dir proto] [--program supg|cpgfb|cpgfb-duty05|cpgfb-paper]
        [--population 100] [--archive bench/original/evolution_runs]

Reads what bench/original/evolution_oracle.sh leaves in OUT:
  original/repNN/<resdir>/population.dat  (bench/original/evosig_population_log.hpp: the parents after
      every epoch; sferes2's gen g is the population after g + 1 generations of children)
  evosig/repNN/run/results/{evolution.csv | parts/evolution_supg_r00.csv} and its checkpoints
      (every 50 generations, give or take 2; the parents' CPPN sizes, decoded with protoc --decode)
At each generation G in {1, 50, 100, ...} reached by both sides (finished or not; n says how many
replicates each side has there): best obj0, the champion's forward displacement (evosig's champion
rule: the living parent with the best obj0 among those with |angle| <= 1 degree, else the living one
with the smallest angle), mean obj2 over the living parents, and the parents' mean CPPN neurons and
connections. Each is compared over replicates by a two-sided Mann-Whitney U test.

Every finished replicate (OUT/SIDE/repNN/DONE) is also kept in the repository, as one CSV of these
metrics per generation, in --archive (bench/original/evolution_runs/SIDE/seedN.csv: N is the authors'
seed, time(0) + pid, from their log; evosig's is the replicate number). A run directory lives on one
machine; the archive outlives it, and replicates archived by earlier sessions count with those in OUT.
"""
import argparse
import glob
import os
import re
import subprocess
import sys

import numpy as np
from scipy import stats

HEADER = 28  # master/checkpoint/checkpoint_file.cc: magic, version, length, checksum


def original_replicates(out, suffix="", population=100):
    reps = {}
    for path in sorted(glob.glob(os.path.join(out, "original" + suffix, "rep*", "*", "population.dat"))):
        rep = path.split(os.sep)[-3]
        by_gen = {}
        for line in open(path):
            f = line.split()
            if len(f) != 11:
                continue  # a line being written
            g = int(f[0]) + 1  # evosig's numbering: generations of children completed
            by_gen.setdefault(g, []).append(
                {"obj0": float(f[2]), "obj1": float(f[3]), "obj2": float(f[4]), "dead": f[5] == "1",
                 "y": float(f[7]), "neurons": int(f[9]), "connections": int(f[10])})
        reps[rep] = {g: metrics_of(pop) for g, pop in by_gen.items() if len(pop) == population}
    return reps


def metrics_of(pop):
    living = [p for p in pop if not p["dead"]]
    best_obj0 = max(p["obj0"] for p in pop)
    ok = [i for i, p in enumerate(pop) if not p["dead"] and p["obj1"] >= -1.0]
    if ok:
        champ = max(ok, key=lambda i: (pop[i]["obj0"], -i))
    elif living:
        champ = min((i for i, p in enumerate(pop) if not p["dead"]), key=lambda i: (-pop[i]["obj1"], -pop[i]["obj0"], i))
    else:
        champ = 0
    return {"best_obj0": best_obj0, "champion_y": pop[champ]["y"],
            "mean_obj2": float(np.mean([p["obj2"] for p in living])) if living else 0.0,
            "cppn_neurons": float(np.mean([p["neurons"] for p in pop])),
            "cppn_connections": float(np.mean([p["connections"] for p in pop]))}


def decode_checkpoint(path, proto_dir):
    payload = open(path, "rb").read()[HEADER:]
    text = subprocess.run(["protoc", "--decode=evosig.v1.Checkpoint", "-I", proto_dir,
                           os.path.join(proto_dir, "checkpoint.proto")],
                          input=payload, capture_output=True, check=True).stdout.decode()
    # Walk the text format: algorithm { generation: G parents { genome { cppn { neurons {..} connections {..} } } } }
    gen, parents, stack, cur = None, [], [], None
    for line in text.splitlines():
        s = line.strip()
        if s.endswith("{"):
            name = s[:-1].strip()
            stack.append(name)
            if stack[-2:] == ["algorithm", "parents"]:
                cur = {"neurons": 0, "connections": 0}
                parents.append(cur)
            elif cur is not None and stack[-4:-1] == ["parents", "genome", "cppn"]:
                cur[name] = cur.get(name, 0) + 1
        elif s == "}":
            if stack[-2:] == ["algorithm", "parents"]:
                cur = None
            stack.pop()
        elif s.startswith("generation:") and stack[-1:] == ["algorithm"]:
            gen = int(s.split(":")[1])
    return gen, parents


def evosig_replicates(out, proto_dir, suffix="", encoding="supg", population=100):
    reps = {}
    for run in sorted(glob.glob(os.path.join(out, "evosig" + suffix, "rep*", "run"))):
        rep = run.split(os.sep)[-2]
        rows = os.path.join(run, "results", "evolution.csv")
        if not os.path.exists(rows):
            rows = os.path.join(run, "results", "parts", "evolution_%s_r00.csv" % encoding)
        if not os.path.exists(rows):
            continue
        m = {}
        for line in open(rows):
            f = line.strip().split(",")
            # The first seven columns (encoding .. mean_obj2) keep their places; later ones were added
            # (results/schema.json), so rows have 8 columns or more.
            if len(f) < 8 or f[0] != encoding:
                continue
            m[int(f[2])] = {"best_obj0": float(f[5]), "champion_y": float(f[3]), "mean_obj2": float(f[6])}
        for ck in sorted(glob.glob(os.path.join(run, "checkpoint", "ckpt-*.pb"))):
            try:
                g, parents = decode_checkpoint(ck, proto_dir)
            except subprocess.CalledProcessError:
                continue
            # A checkpoint is taken after at least interval_batches generations, so it may hold
            # generation 51 for 50: it stands for the nearest multiple of 50 within 2 generations.
            if g is None or len(parents) != population:
                continue
            target = int(round(g / 50.0)) * 50
            key = target if target in m else g  # rows so far may end just before the target
            if abs(g - target) <= 2 and key in m and "cppn_neurons" not in m[key]:
                m[key]["cppn_neurons"] = float(np.mean([p["neurons"] for p in parents]))
                m[key]["cppn_connections"] = float(np.mean([p["connections"] for p in parents]))
        reps[rep] = m
    return reps


METRICS = ("best_obj0", "champion_y", "mean_obj2", "cppn_neurons", "cppn_connections")
ARCHIVE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "evolution_runs")


def seed_of(out, side, rep):
    """The seed a finished replicate ran with, or None if it has not finished."""
    rep_dir = os.path.join(out, side, rep)
    if not os.path.exists(os.path.join(rep_dir, "DONE")):
        return None
    if side.startswith("evosig"):
        return str(int(rep[3:]))
    found = re.search(r"^seed: (\d+)$", open(os.path.join(rep_dir, "log.txt")).read(), re.M)
    return found.group(1) if found else None


def archive(reps, out, side, directory):
    """Writes each finished replicate's metrics to DIRECTORY/SIDE/seedN.csv; returns the unfinished
    ones (no seed yet), by replicate."""
    unfinished = {}
    for rep, by_gen in reps.items():
        seed = seed_of(out, side, rep)
        if seed is None:
            unfinished[rep] = by_gen
            continue
        os.makedirs(os.path.join(directory, side), exist_ok=True)
        with open(os.path.join(directory, side, "seed%s.csv" % seed), "w") as f:
            f.write("generation," + ",".join(METRICS) + "\n")
            for g in sorted(by_gen):
                f.write("%d,%s\n" % (g, ",".join("%.6g" % by_gen[g][k] if k in by_gen[g] else "" for k in METRICS)))
    return unfinished


def archived(directory, side):
    """The replicates archived for SIDE, by seed."""
    reps = {}
    for path in sorted(glob.glob(os.path.join(directory, side, "seed*.csv"))):
        lines = open(path).read().split()
        header = lines[0].split(",")
        m = {}
        for line in lines[1:]:
            f = line.split(",")
            m[int(f[0])] = {k: float(v) for k, v in zip(header[1:], f[1:]) if v != ""}
        reps[os.path.basename(path)[:-4]] = m
    return reps


def with_archive(reps, out, side, directory):
    """The replicates in OUT (the finished ones archived) and those archived before, each once."""
    unfinished = archive(reps, out, side, directory)
    merged = archived(directory, side)
    merged.update({"unfinished-" + rep: by_gen for rep, by_gen in unfinished.items()})
    return merged


def draw_timelines(ax, series, key, marker=None):
    """One line per replicate of each (replicates, colour, label) in SERIES, the label once."""
    for reps, colour, label in series:
        first = True
        for r in reps.values():
            xs = sorted(g for g in r if key in r[g])
            if xs:
                ax.plot(xs, [r[g][key] for g in xs], color=colour, alpha=0.6, lw=1, marker=marker, ms=3,
                        label=label if first else None)
                first = False
    ax.set_xlabel("generation")


def new_figure(columns, size):
    """A headless matplotlib figure of COLUMNS axes side by side."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt.subplots(1, columns, figsize=size)


def save_figure(fig, axes, path):
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    print("wrote", path)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="/work/oracle-runs")
    ap.add_argument("--every", type=int, default=50)
    ap.add_argument("--plot", default=None)
    ap.add_argument("--markdown", default=None)
    ap.add_argument("--program", default="supg", choices=("supg", "cpgfb", "cpgfb-duty05", "cpgfb-paper"))
    ap.add_argument("--archive", default=ARCHIVE)
    ap.add_argument("--population", type=int, default=100, help="as given to evolution_oracle.sh")
    ap.add_argument("--proto-dir", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "proto"))
    args = ap.parse_args()
    pop = "" if args.population == 100 else "-pop%d" % args.population
    suffix = ("" if args.program == "supg" else "-cpgfb") + pop
    # cpgfb-duty05 (the authors' CPG-f/b without its duty-factor output) and cpgfb-paper (also with
    # nn2-2014's CPPN mutations), each against cpgfb's evosig runs
    orig_suffix = "-" + args.program + pop if args.program.startswith("cpgfb-") else suffix
    orig = original_replicates(args.out, orig_suffix, args.population)
    evo = evosig_replicates(args.out, args.proto_dir, suffix, "supg" if args.program == "supg" else "cpg-fb",
                            args.population)
    orig = with_archive(orig, args.out, "original" + orig_suffix, args.archive)
    evo = with_archive(evo, args.out, "evosig" + suffix, args.archive)
    gens = sorted({1} | set(range(args.every, 100001, args.every)))
    lines = ["| generation | metric | authors (median, n) | evosig (median, n) | Mann-Whitney U | p |",
             "|---|---|---|---|---|---|"]
    for g in gens:
        a_reps = [r[g] for r in orig.values() if g in r]
        b_reps = [r[g] for r in evo.values() if g in r]
        if not a_reps and not b_reps:
            continue
        for k in METRICS:
            a = [x[k] for x in a_reps if k in x]
            b = [x[k] for x in b_reps if k in x]
            if len(a) >= 1 and len(b) >= 1:
                u = stats.mannwhitneyu(a, b, alternative="two-sided")
                test = "%.1f | %.3g" % (u.statistic, u.pvalue)
            else:
                test = "- | -"
            fa = "%.3f (%d)" % (np.median(a), len(a)) if a else "- (0)"
            fb = "%.3f (%d)" % (np.median(b), len(b)) if b else "- (0)"
            lines.append("| %d | %s | %s | %s | %s |" % (g, k, fa, fb, test))
    text = "\n".join(lines)
    print("replicates: authors %s; evosig %s" % (
        {k: max(v) if v else 0 for k, v in orig.items()}, {k: max(v) if v else 0 for k, v in evo.items()}))
    print(text)
    if args.markdown:
        open(args.markdown, "w").write(text + "\n")
    if args.plot:
        fig, axes = new_figure(4, (16, 3.6))
        series = ((orig, "tab:red", "authors (%s)" % args.program), (evo, "tab:blue", "evosig"))
        for ax, k in zip(axes, ("best_obj0", "champion_y", "mean_obj2", "cppn_neurons")):
            draw_timelines(ax, series, k, marker="o" if k.startswith("cppn") else None)
            ax.set_title("%s: %s" % (args.program, k) if k == "best_obj0" else k)
        save_figure(fig, axes, args.plot)


if __name__ == "__main__":
    sys.exit(main())
