#!/usr/bin/python3
"""The authors' evolved CPG-f/b genomes, evaluated again by evosig.

    /usr/bin/python3 bench/original/evolved_compare.py [--out /work/oracle-runs] [--build build]
        [--programs cpgfb-duty05-pop20 cpgfb-paper-pop20] [--moved 0.2]
        [--trace-program WORK/bin/hexa_coupledcpgwithfb_hyperneat_duty05_trace_pop20]

compare.py checks the evaluation on random genomes and evosig's own champions; this checks it where
the authors' search went. Every Pareto front that sferes2 dumped (OUT/original-PROGRAM/repNN/<resdir>/
gen_N, boost XML: nn2's DnnFF as afparams, weights, conns, inputs, outputs) is converted to an evosig
genome and evaluated by `evosig-worker eval --encoding cpg-fb`; obj0 and obj1 are recomputed from its
(x, y) as the authors' fitness does (distance to (0, 25) and |atan2(-x, y)|, both rounded to 0.01) and
set beside the objectives the authors' run stored. Only the programs whose CPPN has evosig's two
outputs can be converted (duty factor 0.5: cpgfb-duty05, cpgfb-paper; evolution_oracle.sh).

Weights are developed as sferes2 does, in float: w = float(float(g * 4) - 2) for the gene g in [0, 1]
(phen::Parameters::develop with min -2, max 2). Inputs are linear (the authors' Hnn::develop sets them
so). Identical genomes within one front are evaluated once. The angle of a robot that hardly moved is
ill-conditioned (atan2 of two millimetres), so the angle statistics count only genomes whose stored
displacement is at least --moved metres.

The floor: the same statistics for evosig against itself, each genome evaluated again with every weight
moved by one float32 ulp towards 0 (so it stays in [-2, 2]). A gait whose contacts decide its phase resets
amplifies such a nudge; the authors' float arithmetic against evosig's double is a nudge of that size.

Where they part: with --trace-program (the authors' program built with ORIGINAL_CPGFB_TRACE=1, which
writes every controller call to evosig_trace.dat), each genome is also run by the authors' program
(`--load gen_N -n K`, sferes2's view mode) and its 18 joint targets are set beside evosig's trace step by
step: the first step where they differ by more than 1e-4 rad, and whether a foot's contact differed
(the authors' contact at call k is the state after physics step k - 1) in the steps before it.
"""
import argparse
import glob
import json
import math
import os
import subprocess
import sys
import shutil
import tempfile
import xml.etree.ElementTree as ET

import numpy as np

ACTIVATION = {0: "ACTIVATION_SINE", 1: "ACTIVATION_SIGMOID", 2: "ACTIVATION_GAUSSIAN", 3: "ACTIVATION_LINEAR"}


def developed_weight(gene):
    g = np.float32(gene)
    return float(np.float32(np.float32(g * np.float32(4.0)) + np.float32(-2.0)))


def front_of(dump):
    """[(evosig genome dict, stored objectives)] of one sferes2 gen_N dump."""
    front = []
    for item in ET.parse(dump).getroot().find("x/_pareto_front").findall("item"):
        px = item.find("px")
        cppn = px.find("_gen/_cppn")
        types = [int(float(a.find("_type/_data/item").text)) for a in cppn.find("afparams").findall("item")]
        genes = [float(w.find("_gen/_data/item").text) for w in cppn.find("weights").findall("item")]
        conns = [(int(p.find("first").text), int(p.find("second").text)) for p in cppn.find("conns").findall("item")]
        inputs = [int(i.text) for i in cppn.find("inputs").findall("item")]
        outputs = [int(i.text) for i in cppn.find("outputs").findall("item")]
        if len(inputs) != 5 or len(outputs) != 2:
            raise SystemExit("%s: %d inputs, %d outputs; evosig's CPG-f/b CPPN has 5 and 2" % (dump, len(inputs), len(outputs)))
        order = inputs + outputs + [v for v in range(len(types)) if v not in inputs and v not in outputs]
        ident = {v: n for n, v in enumerate(order)}
        neurons = [{"id": ident[v],
                    "role": "NEURON_ROLE_INPUT" if v in inputs else "NEURON_ROLE_OUTPUT" if v in outputs else "NEURON_ROLE_HIDDEN",
                    "activation": "ACTIVATION_LINEAR" if v in inputs else ACTIVATION[types[v]]} for v in order]
        connections = [{"source": ident[s], "target": ident[t], "weight": developed_weight(g)}
                       for (s, t), g in zip(conns, genes)]
        genome = {"encoding": "ENCODING_CPG_FB",
                  "cppn": {"neurons": neurons, "connections": connections, "next_neuron_id": len(order)}}
        front.append((genome, [float(o.text) for o in px.find("_fit/_objs").findall("item")]))
    return front


def nudged(genome):
    g = json.loads(json.dumps(genome))
    for c in g["cppn"]["connections"]:
        c["weight"] = float(np.nextafter(np.float32(c["weight"]), np.float32(0.0)))
    return g


def evaluate(worker, genome, scratch, trace=None):
    path = os.path.join(scratch, "genome.json")
    with open(path, "w") as f:
        json.dump(genome, f)
    out = subprocess.run([worker, "eval", "--encoding", "cpg-fb", "--genome", path] + (["--trace", trace] if trace else []),
                         capture_output=True, text=True, check=True)
    r = json.loads(out.stdout)
    if r["dead"]:
        return None
    return (-round(math.hypot(r["x"], r["y"] - 25.0) * 100) / 100, -abs(round(r["angle_degrees"], 2)))


def parting(program, dump, k, evosig_trace, scratch):
    """(first step whose targets differ by > 1e-4 rad or None, a contact differed before it, steps),
    against EVOSIG_TRACE, the trace of evosig's evaluation of the same genome."""
    run_dir = os.path.join(scratch, "authors")
    os.makedirs(run_dir, exist_ok=True)
    subprocess.run([program, "--load", os.path.abspath(dump), "-o", "show.txt", "-n", str(k)], cwd=run_dir,
                   capture_output=True, check=True)
    authors = np.loadtxt(os.path.join(run_dir, "evosig_trace.dat"))[1:]  # the first row is the warm-up call
    shutil.rmtree(run_dir)
    with open(evosig_trace) as f:
        header = f.readline().strip().split(",")
    ours = np.loadtxt(evosig_trace, delimiter=",", skiprows=1)
    targets = [header.index("target_leg%d_s%d" % (l, s)) for l in range(6) for s in (1, 2, 3)]
    contacts = [header.index("contact_leg%d" % l) for l in range(6)]
    n = min(len(authors), len(ours))
    a_targets = authors[:n, [2 + 4 * l + s for l in range(6) for s in range(3)]]
    a_contacts = authors[:n, [1 + 4 * l for l in range(6)]]
    apart = np.abs(a_targets - ours[:n, targets]).max(axis=1) > 1e-4
    if not apart.any():
        return None, False, n
    first = int(np.argmax(apart))
    contact_before = any(not np.array_equal(a_contacts[k], ours[k - 1, contacts]) for k in range(1, first + 1))
    return first, contact_before, n


def summary(label, values):
    v = np.array(values)
    return "%s: median %.3f, 90th percentile %.3f, max %.3f" % (label, np.median(v), np.percentile(v, 90), v.max())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="/work/oracle-runs")
    ap.add_argument("--build", default="build")
    ap.add_argument("--programs", nargs="+", default=["cpgfb-duty05-pop20", "cpgfb-paper-pop20"])
    ap.add_argument("--moved", type=float, default=0.2)
    ap.add_argument("--trace-program", default=None)
    args = ap.parse_args()
    worker = os.path.join(args.build, "worker", "evosig-worker")
    rows = []  # (program, stored obj0, stored obj1, evosig obj0 or None, evosig obj1, nudged obj0 or None, nudged obj1)
    partings = []  # (first step apart or None, contact differed before, steps)
    with tempfile.TemporaryDirectory() as scratch:
        for program in args.programs:
            for dump in sorted(glob.glob(os.path.join(args.out, "original-" + program, "rep*", "*", "gen_*"))):
                seen = set()
                for k, (genome, objs) in enumerate(front_of(dump)):
                    key = json.dumps(genome, sort_keys=True)
                    if key in seen:
                        continue
                    seen.add(key)
                    trace = os.path.join(scratch, "evosig.csv") if args.trace_program else None
                    e = evaluate(worker, genome, scratch, trace=trace)
                    n = evaluate(worker, nudged(genome), scratch)
                    rows.append((program, objs[0], objs[1], e[0] if e else None, e[1] if e else None,
                                 n[0] if n else None, n[1] if n else None))
                    if args.trace_program and e is not None:
                        partings.append(parting(args.trace_program, dump, k, trace, scratch))
    if not rows:
        raise SystemExit("no gen_N dumps under %s/original-{%s}" % (args.out, ",".join(args.programs)))
    alive = [r for r in rows if r[3] is not None and r[1] > -1000]
    moved = [r for r in alive if 25.0 + r[1] >= args.moved]
    print("genomes: %d distinct (Pareto fronts of %s); dead in the authors' run %d, dead in evosig only %d" % (
        len(rows), ", ".join(args.programs), sum(r[1] <= -1000 for r in rows),
        sum(r[3] is None and r[1] > -1000 for r in rows)))
    print(summary("|evosig obj0 - authors' obj0| (m), %d genomes" % len(alive), [abs(r[3] - r[1]) for r in alive]))
    print(summary("|evosig obj1 - authors' obj1| (degrees), %d genomes that moved >= %.2f m" % (len(moved), args.moved),
                  [abs(r[4] - r[2]) for r in moved]))
    print("mean signed difference, evosig - authors: obj0 %+.4f m (all), obj1 %+.3f degrees (moved)" % (
        np.mean([r[3] - r[1] for r in alive]), np.mean([r[4] - r[2] for r in moved])))
    print("equal after rounding: obj0 %d of %d, obj1 %d of %d" % (
        sum(abs(r[3] - r[1]) < 0.005 for r in alive), len(alive), sum(abs(r[4] - r[2]) < 0.005 for r in moved), len(moved)))
    both = [r for r in alive if r[5] is not None]
    both_moved = [r for r in both if 25.0 + r[1] >= args.moved]
    print("the floor, evosig against itself with every weight one float ulp towards 0 (%d alive both ways):" % len(both))
    print("  " + summary("|obj0 change| (m)", [abs(r[5] - r[3]) for r in both]))
    print("  " + summary("|obj1 change| (degrees), moved", [abs(r[6] - r[4]) for r in both_moved]))
    print("  unchanged after rounding: obj0 %d of %d, obj1 %d of %d" % (
        sum(abs(r[5] - r[3]) < 0.005 for r in both), len(both), sum(abs(r[6] - r[4]) < 0.005 for r in both_moved),
        len(both_moved)))
    if partings:
        apart = [p for p in partings if p[0] is not None]
        print("step by step against the authors' program (%d genomes, %d control steps each):" % (len(partings), partings[0][2]))
        print("  joint targets within 1e-4 rad at every step: %d" % (len(partings) - len(apart)))
        if apart:
            print("  apart from step %s (median %d); a foot's contact differed first in %d of these %d" % (
                "%d to %d" % (min(p[0] for p in apart), max(p[0] for p in apart)), np.median([p[0] for p in apart]),
                sum(p[1] for p in apart), len(apart)))


if __name__ == "__main__":
    sys.exit(main())
