#!/usr/bin/python3
"""The authors' variation operators (operator-oracle) against evosig's (evosig-operator-walks).

    /usr/bin/python3 bench/original/operator_compare.py [--work /tmp/evosig-original] [--build build]
        [--starts 20] [--walks 100] [--n 2000] [--config-text 'preset: "paper"']
        [--export tests/data/original_operators] [--markdown table.md]

From the same starting genomes (random initial SUPG CPPNs made by the authors' Hnn::random, seed 1)
and the same Direct parent pairs (fixed below), both programs produce: random initial genomes; W walks
of 1,000 successive mutations without selection from each start, with the state after 1, 10, 100 and
1,000; for each parent pair, N SBX crossovers and N full variations (crossover at its rate, then
mutation of each child). Each distribution is compared by a two-sample test (Kolmogorov-Smirnov for
continuous values, chi-squared for counts and categories) and the p-values are printed. --export
writes the authors' distributions (histograms, operator_stats.histogram) with the start genomes and
pairs for the CTest original_operators.
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import operator_stats as ops  # noqa: E402

SEEDS = {"starts": 1, "walks": 2, "init-cppn": 3, "init-direct": 4, "direct": 5}


def make_pairs(path):
    """Four fixed Direct parent pairs, float32 values so both programs read them exactly:
    0 uniform random; 1 equal on genes 0-11 (sferes2-2014's SBX zeroes equal genes); 2 near the
    bounds (0.02/0.98 apart); 3 close parents (|p1 - p2| ~ 0.01)."""
    rng = np.random.default_rng(2015)
    a = rng.random(23).astype(np.float32)
    b = rng.random(23).astype(np.float32)
    equal = b.copy()
    equal[:12] = a[:12]
    lo = np.where(np.arange(23) % 2 == 0, 0.02, 0.9).astype(np.float32)
    hi = np.where(np.arange(23) % 2 == 0, 0.1, 0.98).astype(np.float32)
    close = np.clip(a + np.float32(0.01), 0, 1).astype(np.float32)
    pairs = [("random", a, b), ("equal_genes_0_11", a, equal), ("near_bounds", lo, hi), ("close", a, close)]
    with open(path, "w") as f:
        for name, p, q in pairs:
            f.write("pair %s\n%s\n%s\n" % (name, " ".join("%.9g" % x for x in p), " ".join("%.9g" % x for x in q)))


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout.splitlines()


def produce(binary, work, starts, walks, n, extra=()):
    out = []
    out += run([binary, "--seed", str(SEEDS["init-cppn"]), *extra, "init-cppn", str(n)])
    out += run([binary, "--seed", str(SEEDS["walks"]), *extra, "walks", starts, str(walks),
                *[str(s) for s in ops.WALK_STEPS]])
    out += run([binary, "--seed", str(SEEDS["init-direct"]), *extra, "init-direct", str(n // 20)])
    out += run([binary, "--seed", str(SEEDS["direct"]), *extra, "direct", os.path.join(work, "pairs.txt"), str(n)])
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", default=os.environ.get("EVOSIG_ORIGINAL_WORK", "/tmp/evosig-original"))
    ap.add_argument("--build", default="build")
    ap.add_argument("--starts", type=int, default=20)
    ap.add_argument("--walks", type=int, default=100)
    ap.add_argument("--n", type=int, default=2000)
    ap.add_argument("--config-text", default=None)
    ap.add_argument("--export", default=None)
    ap.add_argument("--markdown", default=None)
    args = ap.parse_args()

    oracle = os.path.join(args.work, "bin", "operator-oracle")
    evosig = os.path.join(args.build, "bench", "evolution", "evosig-operator-walks")
    work = os.path.join(args.work, "operators")
    os.makedirs(work, exist_ok=True)
    starts = os.path.join(work, "starts.txt")
    run([oracle, "--seed", str(SEEDS["starts"]), "write-starts", str(args.starts), starts])
    make_pairs(os.path.join(work, "pairs.txt"))

    theirs = ops.parse(produce(oracle, work, starts, args.walks, args.n))
    extra = ["--config-text", args.config_text] if args.config_text else []
    ours = ops.parse(produce(evosig, work, starts, args.walks, args.n, extra))
    dt, de = ops.distributions(theirs), ops.distributions(ours)
    assert [x[0] for x in dt] == [x[0] for x in de], "the two programs produced different sets of distributions"

    rows, direct_rows = [], {}
    for (name, kind, a), (_, _, b) in zip(dt, de):
        test, p = ops.two_sample(kind, a, b)
        chi = ops.chi2_against_histogram(ops.histogram(kind, a), b)
        row = (name, kind, len(a), len(b), ops.summary(kind, a), ops.summary(kind, b), test, p, chi)
        if name.startswith("direct ") and " gene " in name:
            group = name.split(" gene ")[0] + " (" + name.split("(")[-1]
            direct_rows.setdefault(group, []).append(row)
        else:
            rows.append(row)

    lines = ["| distribution | n authors | n evosig | authors | evosig | test | p | p (χ², CI bins) |",
             "|---|---|---|---|---|---|---|---|"]
    for name, kind, na, nb, sa, sb, test, p, chi in rows:
        flag = " **" if p < 0.001 else ""
        lines.append("| %s | %d | %d | %s | %s | %s | %.3g%s | %.3g |" % (name, na, nb, sa, sb, test, p, flag, chi))
    for group, rs in direct_rows.items():
        ps = [r[7] for r in rs]
        cs = [r[8] for r in rs]
        lines.append("| %s, 23 genes | %d each | %d each | | | KS per gene | min %.3g, %d below 0.001 | min %.3g |"
                     % (group, rs[0][2], rs[0][3], min(ps), sum(p < 0.001 for p in ps), min(cs)))
    text = "\n".join(lines)
    print(text)
    print("\nper gene (KS p):")
    for group, rs in direct_rows.items():
        print(group + ": " + " ".join("%.2g" % r[7] for r in rs))
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text + "\n")

    if args.export:
        os.makedirs(args.export, exist_ok=True)
        # Not exported: child 0 of a full Direct variation, whose order differs by design (see
        # operator_stats.distributions); the random child of the same trials is.
        hist = {name: ops.histogram(kind, a) for name, kind, a in dt
                if not (name.startswith("direct variation") and name.endswith("(child 0)"))}
        meta = {"what": "the authors' variation operators (bench/original/operator_oracle.cpp over nn2 72f4291 "
                        "DnnFF/gen::Hnn with hexa_supg_hyperneat.cpp's Params, sferes2-2014 EvoFloat), "
                        "made by bench/original/operator_compare.py",
                "seeds": SEEDS, "starts": args.starts, "walks_per_start": args.walks, "n": args.n,
                "walk_steps": list(ops.WALK_STEPS)}
        with open(os.path.join(args.export, "distributions.json"), "w") as f:
            json.dump({"meta": meta, "distributions": hist}, f, separators=(",", ":"))
        for name in ("starts.txt", "pairs.txt"):
            with open(os.path.join(work, name)) as src, open(os.path.join(args.export, name), "w") as dst:
                dst.write(src.read())
        print("exported to", args.export)


if __name__ == "__main__":
    main()
