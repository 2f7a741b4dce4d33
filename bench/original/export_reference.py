#!/usr/bin/env python3
"""Exports what the authors' SUPG evaluation produced for chosen genomes, as test data for evosig's
CI (tests/data/original_supg/): NAME.genome.json, the genome (weights as both programs saw them), and
NAME.original.json, the original's final forward displacement, dead flag and gait matrix as an
EvaluationResult. These are measured outcomes of their
program, not their code. Run after compare.py (it reads compare.py's work dir).

  /usr/bin/python3 bench/original/export_reference.py [--work /tmp/evosig-original] NAME... --out DIR
"""
import argparse
import base64
import csv
import json
import os


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--work", default="/tmp/evosig-original")
    p.add_argument("--out", required=True)
    p.add_argument("names", nargs="+")
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    report = json.load(open(os.path.join(args.work, "report.json")))["default"]
    rows = {r["name"]: r for r in report["rows"]}
    for name in args.names:
        row = rows[name]
        with open(os.path.join(args.work, "runs", "default", "original", name + ".csv"), newline="") as f:
            steps = list(csv.DictReader(f))
        # Row-major C[t][leg], bit k = entry k, least significant bit first: evosig's packing.
        bits = [int(s[f"contact_leg{leg}"]) for s in steps for leg in range(6)]
        packed = bytearray((len(bits) + 7) // 8)
        for k, b in enumerate(bits):
            if b:
                packed[k // 8] |= 1 << (k % 8)
        genome = json.load(open(os.path.join(args.work, "genomes", name + ".json")))
        with open(os.path.join(args.out, name + ".genome.json"), "w") as f:
            json.dump(genome, f, indent=1)
            f.write("\n")
        # What the original produced, as an evosig EvaluationResult (protobuf JSON; bytes in base64).
        outcome = {"y": row["orig_y"], "dead": row["orig_dead"], "contactRows": len(steps), "contactLegs": 6,
                   "contacts": base64.b64encode(bytes(packed)).decode()}
        with open(os.path.join(args.out, name + ".original.json"), "w") as f:
            json.dump(outcome, f, indent=1)
            f.write("\n")
        print(f"{name}: y {row['orig_y']:.6f}, {len(steps)} rows")


if __name__ == "__main__":
    main()
