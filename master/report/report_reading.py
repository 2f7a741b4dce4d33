"""What the report reads: the run directory (config.textproto, results/ through results/schema.json),
the encodings' order and labels, and the paper's numbers (paper_numbers.json). No HTML, no figures.
"""

import csv
import fnmatch
import json
import os
import re

# The encodings in the report's order, with their labels: results/schema.json's "encodings" (the C++
# registry, common/genome/encoding.h, written by the master) replaces these when the run has it;
# these are the paper's five, for a run written before it did.
ENCODINGS = ["direct", "cpg", "cpg-fb", "ann", "supg"]
LABEL = {"direct": "Direct", "cpg": "CPG", "cpg-fb": "CPG-f/b", "ann": "ANN", "supg": "SUPG"}
PAPER_ENCODINGS = tuple(ENCODINGS)  # the five the paper reports numbers for (its rows are always shown)
COLOR = {"direct": "#1f77b4", "cpg": "#2ca02c", "cpg-fb": "#9467bd", "ann": "#d62728",
         "supg": "#ff7f0e"}
SCENARIO = {1: "Scenario 1: right-middle leg removed",
            2: "Scenario 2: right- and left-middle legs removed",
            3: "Scenario 3: right-middle and left-rear legs removed"}
SUPPLEMENT_TABLE = {1: "S3", 2: "S4", 3: "S5"}

# The paper's numbers a reproduction is read against, with their sources: paper_numbers.json (beside
# this script; checked against docs/protocol.md §9 by tests/report/paper_numbers_test.py).
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "paper_numbers.json"), encoding="utf-8") as _f:
    PAPER = json.load(_f)
PAPER_FINAL_DISPLACEMENT = {e: tuple(v) for e, v in PAPER["final_displacement"]["values"].items()}
PAPER_SIGNATURE = {e: tuple(v) for e, v in PAPER["signature_k1"]["values"].items()}  # (decrement %, f2)
PAPER_SUPG_RECOVERY = {int(s): g for s, g in PAPER["supg_recovery_generations"]["values"].items()}
PAPER_F2_LOW_INTENSITY = PAPER["f2_low_intensity"]["values"]
PAPER_GAIT_FREQUENCY = {**{e: f"{hz} ({PAPER['gait_frequency']['fixed_note']})"
                           for e, hz in PAPER["gait_frequency"]["fixed"].items()},
                        **{e: f"{m:.2f} ± {iqr:.2f}" for e, (m, iqr) in PAPER["gait_frequency"]["values"].items()}}


# ---------------------------------------------------------------------------------------------
# Reading


def read_csv(path):
    """Rows of a CSV as dicts, or None if the file is absent."""
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def load_schema(results):
    """results/schema.json: the one declaration of every table (file or pattern -> columns), which the
    C++ writes beside them; None for a run directory written before it existed."""
    path = os.path.join(results, "schema.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        schema = json.load(f)
    use_encodings(schema.pop("encodings", None))
    return schema


def use_encodings(registered):
    """Takes the order and labels of the encodings from the schema's list, if it has one."""
    if registered:
        ENCODINGS[:] = [e["name"] for e in registered]
        LABEL.clear()
        LABEL.update({e["name"]: e["label"] for e in registered})


def read_result_table(results, schema, name, uses=()):
    """Rows of results/NAME as dicts, or None if absent. The file's header must be the one the schema
    declares for it, and every column this script uses (`uses`) must be declared, or the report stops
    saying which: a renamed column fails here, not as a KeyError deep in a figure."""
    path = os.path.join(results, name)
    rows = read_csv(path)
    if rows is None or schema is None:
        return rows
    declared = next((cols for pattern, cols in schema.items() if fnmatch.fnmatchcase(name, pattern)), None)
    if declared is None:
        raise ValueError(f"results/schema.json declares no table {name}")
    with open(path, newline="") as f:
        header = next(csv.reader(f), [])
    if header != declared:
        raise ValueError(f"{name}: header {header} differs from results/schema.json {declared}")
    missing = [c for c in uses if c not in declared]
    if missing:
        raise ValueError(f"{name}: the report uses columns {missing} that results/schema.json does not declare")
    return rows


def num(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return float("nan")


def ordered(encodings):
    """The registry's order (ENCODINGS), then any other name alphabetically (as the C++ side orders them)."""
    known = [e for e in ENCODINGS if e in encodings]
    return known + sorted(e for e in encodings if e not in ENCODINGS)


def label(encoding):
    return LABEL.get(encoding, encoding)


class Run:
    def __init__(self, run_dir):
        self.dir = run_dir
        results = os.path.join(run_dir, "results")
        self.results = results
        config_path = os.path.join(run_dir, "config.textproto")
        self.config = open(config_path).read() if os.path.exists(config_path) else None
        self.surrogate = is_surrogate(run_dir, self.config)
        # Every table through the schema the C++ wrote beside them (results/schema.json).
        schema = load_schema(results)

        def table(name, uses=()):
            return read_result_table(results, schema, name, uses)

        self.scale = table("stats/scale.csv")
        self.timeline = table("stats/performance_timeline.csv")
        self.recovery_timeline = table("stats/recovery_timeline.csv")
        self.medians = table("stats/medians.csv")
        self.kruskal = table("stats/kruskal_wallis.csv")
        self.samples_rows = table("stats/samples.csv")
        self.beneficial = table("beneficial.csv")
        self.kde_summary = table("kde/summary.csv")
        self.champions = table("champions.csv", ["encoding", "replicate", "gait"])
        self.unchanged = table("stats/unchanged_mutants.csv")
        self.signature_medians = table("stats/signature_medians.csv")
        self.evolution = None  # read on demand (genome_size_figures): one row per run and generation
        self.read_table = table
        self.pairwise = {}
        for name in ["s1_final_performance", "s2_beneficial_mutations",
                     "s2_beneficial_mutations_strict", "s3_recovery_scenario1",
                     "s4_recovery_scenario2", "s5_recovery_scenario3"]:
            self.pairwise[name] = table(f"stats/{name}.csv")
        self.samples = {}  # quantity -> encoding -> [values]
        for row in self.samples_rows or []:
            self.samples.setdefault(row["quantity"], {}).setdefault(row["encoding"], []).append(
                num(row["value"]))
        self.median = {}  # (quantity, encoding) -> row
        for row in self.medians or []:
            self.median[(row["quantity"], row["encoding"])] = row

    def kde_path(self, encoding, intensity_label):
        return os.path.join(self.results, "kde", f"signature_{encoding}_k{intensity_label}.csv")

    def intensities(self):
        """Intensity labels as the C++ side formats them ({:g}), ascending."""
        values = sorted({num(r["intensity"]) for r in self.kde_summary or []})
        return [format(v, "g") for v in values]

    def scenarios(self):
        found = set()
        for quantity in self.samples:
            if quantity.startswith("generations_to_85_scenario"):
                found.add(int(quantity[len("generations_to_85_scenario"):]))
        return sorted(found)


def is_surrogate(run_dir, config_text):
    """The run's config says `surrogate: true`, or its results carry the SURROGATE.txt marker."""
    marked = os.path.exists(os.path.join(run_dir, "results", "SURROGATE.txt"))
    return marked or bool(config_text and re.search(r"^surrogate:\s*true\b", config_text, re.M))


def genome_size_rows(run):
    """encoding -> replicate -> [(generation, champion neurons, champion connections, population
    median neurons, median connections)] from evolution.csv; None when the table is absent."""
    if run.evolution is None:
        run.evolution = run.read_table("evolution.csv", ["champion_cppn_neurons", "champion_cppn_connections",
                                                         "median_cppn_neurons", "median_cppn_connections"])
    if run.evolution is None:
        return None
    by = {}
    for r in run.evolution:
        by.setdefault(r["encoding"], {}).setdefault(int(r["replicate"]), []).append(
            (int(r["generation"]), num(r["champion_cppn_neurons"]), num(r["champion_cppn_connections"]),
             num(r["median_cppn_neurons"]), num(r["median_cppn_connections"])))
    return by
