#!/usr/bin/python3
"""Digests of a run's results/ tree as it was before issue 21 added its columns and tables, so a run
with signature.unchanged_mutants KEEP (the default) can be checked byte for byte against one made
before them (tests/data/smoke_results.sha256, checked by tests/system/test_keep_identity.sh).

    result_digest.py RESULTS_DIR            print "sha256  path" per file, sorted
    result_digest.py RESULTS_DIR GOLDEN     compare with GOLDEN; exit 1 naming every difference
    result_digest.py --before RESULTS_DIR   print the digests of a tree made before issue 21 (to make
                                            GOLDEN: nothing to cut; schema.json as canonical JSON)

Every file is hashed as it is, except: the added columns (declared in results/schema.json, listed in
ADDED_COLUMNS) are cut from the CSVs that have them and from their headerless part files (where
they are the last fields of each row); results/schema.json is compared without the added tables and
columns, as canonical JSON, and without the added keys (ADDED_KEYS, which must hold what they say);
the added tables (ADDED_TABLES) are left out, but must be declared in schema.json. Anything else
that differs, or any other new or missing file, is a failure.
"""

import hashlib
import json
import os
import sys

# Issue 21's columns, per table (in the order they were appended), and its new tables.
ADDED_COLUMNS = {
    "evolution.csv": ["champion_cppn_neurons", "champion_cppn_connections", "median_cppn_neurons",
                      "median_cppn_connections"],
    "champions.csv": ["cppn_neurons", "cppn_connections"],
    "signature.csv": ["genome_unchanged", "draws", "predicted_unchanged"],
}
PART_PREFIX = {"evolution_": "evolution.csv", "champion_": "champions.csv", "signature_": "signature.csv"}
ADDED_TABLES = ["stats/unchanged_mutants.csv", "stats/signature_medians.csv"]
# Issue 22's: the registered encodings, in order, with their labels (the report's order and names).
ADDED_KEYS = {"encodings": [{"name": "direct", "label": "Direct"}, {"name": "cpg", "label": "CPG"},
                            {"name": "cpg-fb", "label": "CPG-f/b"}, {"name": "ann", "label": "ANN"},
                            {"name": "supg", "label": "SUPG"}]}


def cut_columns(text, keep):
    lines = text.split("\n")
    return "\n".join(",".join(line.split(",")[:keep]) if line else line for line in lines)


def canonical_bytes(results, relative, before=False):
    path = os.path.join(results, relative)
    with open(path, "rb") as f:
        data = f.read()
    if relative == "schema.json" and before:
        return json.dumps(json.loads(data), sort_keys=True).encode()
    if before:
        return data
    if relative == "schema.json":
        schema = json.loads(data)
        for key, value in ADDED_KEYS.items():
            if schema.pop(key, None) != value:
                raise ValueError(f"schema.json: {key} is not {value}")
        for table in ADDED_TABLES:
            if table not in schema:
                raise ValueError(f"schema.json does not declare the added table {table}")
            del schema[table]
        for table, added in ADDED_COLUMNS.items():
            if schema.get(table, [])[-len(added):] != added:
                raise ValueError(f"schema.json: {table} does not end with the added columns {added}")
            schema[table] = schema[table][:-len(added)]
        return json.dumps(schema, sort_keys=True).encode()
    table = relative if relative in ADDED_COLUMNS else None
    if relative.startswith("parts/"):
        name = relative[len("parts/"):]
        table = next((t for prefix, t in PART_PREFIX.items() if name.startswith(prefix)), None)
    if table is None:
        return data
    text = data.decode()
    if relative == table:  # the merged table: its header names the columns
        header = text.split("\n", 1)[0].split(",")
        added = ADDED_COLUMNS[table]
        if header[-len(added):] != added:
            raise ValueError(f"{relative}: header {header} does not end with the added columns {added}")
        return cut_columns(text, len(header) - len(added)).encode()
    # A part file: the same fields without the header.
    with open(os.path.join(results, table)) as f:
        width = len(f.readline().rstrip("\n").split(","))
    return cut_columns(text, width - len(ADDED_COLUMNS[table])).encode()


def digests(results, before=False):
    out = {}
    for root, _, files in os.walk(results):
        for name in files:
            relative = os.path.relpath(os.path.join(root, name), results)
            if relative in ADDED_TABLES:
                continue
            out[relative] = hashlib.sha256(canonical_bytes(results, relative, before)).hexdigest()
    return dict(sorted(out.items()))


def main(argv):
    before = "--before" in argv
    argv = [a for a in argv if a != "--before"]
    if len(argv) not in (2, 3) or not os.path.isdir(argv[1]) or (before and len(argv) != 2):
        print(__doc__, file=sys.stderr)
        return 2
    mine = digests(argv[1], before)
    if len(argv) == 2:
        for relative, digest in mine.items():
            print(f"{digest}  {relative}")
        return 0
    golden = {}
    with open(argv[2]) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                digest, relative = line.rstrip("\n").split("  ", 1)
                golden[relative] = digest
    problems = [f"missing: {r}" for r in golden if r not in mine]
    problems += [f"new (not declared as added): {r}" for r in mine if r not in golden]
    problems += [f"differs: {r}" for r in golden if r in mine and mine[r] != golden[r]]
    for p in problems:
        print("result_digest: " + p, file=sys.stderr)
    print(f"result_digest: {len(golden)} files compared, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
