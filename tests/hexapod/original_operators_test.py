#!/usr/bin/python3
"""CTest original_operators: evosig's variation operators against the authors' distributions.

The authors' distributions (tests/data/original_operators/distributions.json) were exported by
bench/original/operator_compare.py from bench/original/operator_oracle.cpp, i.e. from nn2's DnnFF in
gen::Hnn with hexa_supg_hyperneat.cpp's Params and sferes2-2014's EvoFloat; the start genomes and
Direct parent pairs they came from are beside them. This test makes the same distributions with
evosig-operator-walks (fixed seeds, so it is deterministic) and compares each with a two-sample
chi-squared test on the exported bins (operator_stats.chi2_against_histogram). With m
distributions, it fails when any p < 0.001 / m (Bonferroni: a family-wise false-alarm rate of 0.001
for operators that agree).

It also checks that it can fail: each --must-differ config (an option known to differ from the
authors' code) must give at least one p below the threshold.

    original_operators_test.py --walks BIN --data DIR [--must-differ TEXT]...
"""
import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "bench", "original"))
import operator_stats as ops  # noqa: E402


def evosig_lines(binary, data, meta, config_text=None, parts=("cppn", "direct")):
    seeds = meta["seeds"]
    extra = ["--config-text", config_text] if config_text else []
    n = str(meta["n"])
    out = []

    def run(*cmd):
        out.extend(subprocess.run([binary, *cmd], check=True, capture_output=True, text=True).stdout.splitlines())

    if "cppn" in parts:
        run("--seed", str(seeds["init-cppn"]), *extra, "init-cppn", n)
        run("--seed", str(seeds["walks"]), *extra, "walks", os.path.join(data, "starts.txt"),
            str(meta["walks_per_start"]), *[str(s) for s in meta["walk_steps"]])
    if "direct" in parts:
        run("--seed", str(seeds["init-direct"]), *extra, "init-direct", str(meta["n"] // 20))
        run("--seed", str(seeds["direct"]), *extra, "direct", os.path.join(data, "pairs.txt"), n)
    return out


def compare(reference, lines):
    ours = {name: (kind, values) for name, kind, values in ops.distributions(ops.parse(lines))}
    rows = []
    for name, h in reference.items():
        if name not in ours:
            raise SystemExit("evosig made no distribution '%s'" % name)
        kind, values = ours[name]
        rows.append((name, h["n"], len(values), ops.chi2_against_histogram(h, values)))
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--walks", required=True, help="evosig-operator-walks")
    ap.add_argument("--data", required=True, help="tests/data/original_operators")
    ap.add_argument("--must-differ", action="append", default=[],
                    help="PARTS:CONFIG_TEXT, e.g. direct:direct_variation { sbx_equal_genes: SBX_EQUAL_GENES_ZERO }")
    args = ap.parse_args()
    with open(os.path.join(args.data, "distributions.json")) as f:
        doc = json.load(f)
    meta, reference = doc["meta"], doc["distributions"]
    threshold = 0.001 / len(reference)

    rows = compare(reference, evosig_lines(args.walks, args.data, meta))
    failed = [r for r in rows if r[3] < threshold]
    print("%d distributions, threshold p < %.2g (0.001 / %d)" % (len(rows), threshold, len(rows)))
    for name, na, nb, p in rows:
        if not name.startswith("direct ") or p < threshold:
            print("%-55s n %5d / %5d  p %.3g%s" % (name, na, nb, p, "  FAIL" if p < threshold else ""))
    direct = [r[3] for r in rows if r[0].startswith("direct ")]
    if direct:
        print("direct per-gene distributions: %d, min p %.3g" % (len(direct), min(direct)))
    ok = not failed

    for spec in args.must_differ:
        parts, text = spec.split(":", 1)
        parts = tuple(parts.split(","))
        sub = {k: v for k, v in reference.items()
               if ("cppn" in parts and not k.startswith(("direct", "init direct"))) or
               ("direct" in parts and k.startswith(("direct", "init direct")))}
        r = compare(sub, evosig_lines(args.walks, args.data, meta, 'preset: "paper" ' + text, parts))
        low = [x for x in r if x[3] < threshold]
        print("must differ (%s): %d of %d distributions below the threshold, min p %.3g (%s)"
              % (text, len(low), len(r), min(x[3] for x in r), low[0][0] if low else "-"))
        if not low:
            print("FAIL: the test cannot tell this option from the authors' operators")
            ok = False
    if not ok:
        print("FAIL: evosig's operators differ from the authors' (see above)")
        return 1
    print("evosig's operators agree with the authors' distributions")
    return 0


if __name__ == "__main__":
    sys.exit(main())
