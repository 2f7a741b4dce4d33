#!/usr/bin/python3
"""CTest map_elites_insertion_vectors: the MAP-Elites insertion test vectors, and the rule they pin.

tests/data/map_elites_insertion/ holds a candidate stream (stream.txt, from make_stream.py) and what the
authors' insertion code did with it (trace.txt: inserted or not, per candidate; archive.txt: the final
archive cell by cell), exported from GECCO16's own _add_to_archive (README.md there). This test
  1. makes the stream again and requires it byte for byte (the generator and the data agree);
  2. replays it with a reference written from the authors' code, in their arithmetic (float32 values,
     the cell from round(4 p) with p = min(1, d), the fitness difference and the tolerance 0.05 in
     float32, the squared distances summed into a float32), and requires their trace and archive exactly.
It can fail: --must-differ double replays the rule in double precision, which must disagree with the
authors somewhere (the epsilon cases of the stream are built on values whose difference rounds to either
side of 0.05 in float32).

    insertion_vectors_test.py --data DIR [--must-differ double]
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

F = np.float32


def read_stream(path):
    out = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        f = line.split()
        out.append((int(f[0]), f[1] == "1", [F(x) for x in f[2:8]], F(f[8])))
    return out


def replay(stream, precision="float32"):
    T = F if precision == "float32" else np.float64
    eps = T(0.05)

    def point(d):
        return [min(T(1.0), T(x)) for x in d]

    def cell(p):
        # behav_pos = round(p * (5 - 1.0)) in double; C's round: halves away from zero
        return tuple(min(int(math.floor(float(x) * 4.0 + 0.5)), 4) for x in p)

    def dist_center(p):
        s = T(0.0)
        for x in p:
            c = T(T(math.floor(float(T(x * T(4))) + 0.5)) / T(4))
            diff = T(x - c)
            s = T(float(s) + float(diff) * float(diff))  # pow(float, 2) is a double, added to a float
        return T(math.sqrt(float(s)))

    archive, trace = {}, []
    for cid, dead, desc, fit in stream:
        if dead:
            trace.append((cid, 0))
            continue
        fit = T(fit)
        p = point(desc)
        k = cell(p)
        e = archive.get(k)
        ok = (e is None or T(fit - e[1]) > eps
              or (abs(T(fit - e[1])) <= eps and dist_center(p) < dist_center(point(e[2]))))
        if ok:
            archive[k] = (cid, fit, desc)
        trace.append((cid, int(ok)))
    return archive, trace


def read_archive(path):
    out = {}
    for line in open(path):
        f = line.split()
        out[tuple(int(c) for c in f[1])] = (int(f[2]), F(f[3]), [F(x) for x in f[4:10]])
    return out


def read_trace(path):
    return [tuple(int(v) for v in line.split()) for line in open(path) if line.strip()]


def agree(archive, trace, want_archive, want_trace):
    bad = [t for t, w in zip(trace, want_trace) if t != w]
    if len(trace) != len(want_trace):
        bad.append(("length", len(trace), len(want_trace)))
    cells = set(archive) | set(want_archive)
    wrong = [c for c in cells if c not in archive or c not in want_archive
             or archive[c][0] != want_archive[c][0] or F(archive[c][1]) != want_archive[c][1]]
    return bad, wrong


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", required=True)
    ap.add_argument("--must-differ", action="append", default=[], choices=["double"])
    args = ap.parse_args()
    failed = False

    with tempfile.TemporaryDirectory() as tmp:
        again = os.path.join(tmp, "stream.txt")
        subprocess.run([sys.executable, os.path.join(args.data, "make_stream.py"), again], check=True)
        if open(again, "rb").read() != open(os.path.join(args.data, "stream.txt"), "rb").read():
            print("FAIL: make_stream.py no longer writes stream.txt")
            failed = True

    stream = read_stream(os.path.join(args.data, "stream.txt"))
    want_archive = read_archive(os.path.join(args.data, "archive.txt"))
    want_trace = read_trace(os.path.join(args.data, "trace.txt"))
    archive, trace = replay(stream)
    bad, wrong = agree(archive, trace, want_archive, want_trace)
    print("float32 reference: %d candidates, %d inserted, %d cells; %d trace and %d cell disagreements" % (
        len(trace), sum(t[1] for t in trace), len(archive), len(bad), len(wrong)))
    if bad or wrong:
        print("FAIL: first disagreements: %s %s" % (bad[:5], wrong[:5]))
        failed = True

    for variant in args.must_differ:
        archive, trace = replay(stream, precision="float64")
        bad, wrong = agree(archive, trace, want_archive, want_trace)
        print("%s replay: %d trace and %d cell disagreements (must be > 0)" % (variant, len(bad), len(wrong)))
        if not bad and not wrong:
            print("FAIL: the %s replay agrees with the authors, so the test could not tell it apart" % variant)
            failed = True
    print("FAILED" if failed else "OK")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
