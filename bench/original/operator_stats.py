"""Distributions of the variation operators' output and their two-sample tests.

Shared by bench/original/operator_compare.py (the authors' operators against evosig's, from both
programs' lines) and tests/hexapod/original_operators_test.py (evosig's against the exported authors'
histograms). Input: the lines of operator-oracle / evosig-operator-walks (see operator_oracle.cpp).

Every distribution is a sample of independent draws: one value per genome (or per walk), never values
pooled within a genome, except where the genome's values are themselves independent draws (the 8
weights and 2 output activations of a random initial CPPN, the 23 genes of a random Direct genome).
Where a genome holds several values (weights, hidden activations), one is picked per genome with an
index drawn from a fixed-seed stream that does not look at the values, so both sides pick the same way.
"""
import numpy as np
from scipy import stats

WALK_STEPS = (1, 10, 100, 1000)
ACTIVATIONS = ("sine", "sigmoid", "gaussian", "linear", "tanh")


def parse(lines):
    """-> {"cppn": [records], "direct": [records]}"""
    cppn, direct = [], []
    for line in lines:
        f = line.split()
        if not f:
            continue
        if f[0] == "cppn":
            cppn.append({
                "start": int(f[1]), "walk": int(f[2]), "step": int(f[3]), "neurons": int(f[4]),
                "connections": int(f[5]), "hidden": int(f[6]), "act0": int(f[7]), "act1": int(f[8]),
                "unchanged": int(f[9]),
                "hidden_acts": [] if f[10] == "-" else [int(x) for x in f[10].split(",")],
                "weights": [] if f[11] == "-" else [float(x) for x in f[11].split(",")],
            })
        elif f[0] == "direct":
            direct.append({"pair": int(f[1]), "mode": f[2], "trial": int(f[3]), "child": int(f[4]),
                           "genes": np.array([float(x) for x in f[5].split(",")])})
        else:
            raise ValueError("unexpected line: " + line[:60])
    return {"cppn": cppn, "direct": direct}


def _pick(records, key, seed):
    """One value of records[i][key] per record (a list), the index from a value-blind fixed stream."""
    rng = np.random.default_rng(seed)
    out = []
    for r in records:
        k = rng.integers(1 << 30)  # drawn for every record, so the picks do not depend on the sizes
        if r[key]:
            out.append(r[key][k % len(r[key])])
    return out


def distributions(parsed):
    """-> list of (name, kind, values); kind is "count", "category" or "continuous"."""
    d = []
    init = [r for r in parsed["cppn"] if r["step"] == 0]
    if init:
        d.append(("init cppn: neurons", "count", [r["neurons"] for r in init]))
        d.append(("init cppn: connections", "count", [r["connections"] for r in init]))
        d.append(("init cppn: output activations (both outputs)", "category",
                  [r["act0"] for r in init] + [r["act1"] for r in init]))
        d.append(("init cppn: weights (all 8)", "continuous", [w for r in init for w in r["weights"]]))
    for step in WALK_STEPS:
        rs = [r for r in parsed["cppn"] if r["step"] == step]
        if not rs:
            continue
        p = "walk %d: " % step
        d.append((p + "connections", "count", [r["connections"] for r in rs]))
        d.append((p + "neurons", "count", [r["neurons"] for r in rs]))
        d.append((p + "hidden neurons", "count", [r["hidden"] for r in rs]))
        d.append((p + "output 0 activation", "category", [r["act0"] for r in rs]))
        d.append((p + "output 1 activation", "category", [r["act1"] for r in rs]))
        d.append((p + "hidden activation (one per walk)", "category", _pick(rs, "hidden_acts", 1000 + step)))
        d.append((p + "weight (one per walk)", "continuous", _pick(rs, "weights", 2000 + step)))
        d.append((p + "unchanged", "category", [r["unchanged"] for r in rs]))
    init_d = [r for r in parsed["direct"] if r["mode"] == "init"]
    if init_d:
        d.append(("init direct: genes (all 23)", "continuous", list(np.concatenate([r["genes"] for r in init_d]))))
    pairs = sorted({r["pair"] for r in parsed["direct"] if r["mode"] != "init"})
    # Child 0 of each trial, and a child drawn by a value-blind coin per trial: the order of the two
    # children differs between the programs where they are copies (EvoFloat::cross flips a coin to
    # give child 0 the first or the second parent, evosig gives it the first), which NSGA-II does not
    # see: both children join the population. The random child is the marginal it sees.
    for mode, which in (("sbx", "child 0"), ("variation", "child 0"), ("variation", "a random child")):
        for p in pairs:
            rs = [r for r in parsed["direct"] if r["mode"] == mode and r["pair"] == p]
            if not rs:
                continue
            by_trial = {}
            for r in rs:
                by_trial.setdefault(r["trial"], {})[r["child"]] = r["genes"]
            trials = sorted(by_trial)
            if which == "child 0":
                m = np.array([by_trial[t][0] for t in trials])
            else:
                coins = np.random.default_rng(3000 + p).integers(2, size=len(trials))
                m = np.array([by_trial[t][int(c)] for t, c in zip(trials, coins)])
            for g in range(m.shape[1]):
                d.append(("direct %s pair %d gene %d (%s)" % (mode, p, g, which), "continuous", list(m[:, g])))
    return d


def _bins_for(values, min_count=10):
    """Bins over sorted distinct values of the reference such that each holds >= min_count of it."""
    v, c = np.unique(np.asarray(values), return_counts=True)
    groups, acc, cur = [], 0, []
    for x, n in zip(v, c):
        cur.append(x)
        acc += n
        if acc >= min_count:
            groups.append(cur)
            cur, acc = [], 0
    if cur:
        if groups:
            groups[-1].extend(cur)
        else:
            groups.append(cur)
    return [g[0] for g in groups]  # lower bound of each bin


def histogram(kind, values, quantiles=20):
    """A compact, exportable summary of the reference distribution that the chi-squared test uses.
    count/category: counts per value. continuous: atoms (values held by >= 1 % of the sample, e.g.
    the clipped bounds or a copied parent gene) then quantile bins of the rest."""
    values = np.asarray(values, dtype=float)
    if kind in ("count", "category"):
        v, c = np.unique(values.astype(int), return_counts=True)
        return {"kind": kind, "n": int(len(values)), "values": [int(x) for x in v], "counts": [int(x) for x in c]}
    v, c = np.unique(values, return_counts=True)
    atoms = [float(x) for x, n in zip(v, c) if n >= max(10, 0.01 * len(values))]
    rest = values[~np.isin(values, atoms)]
    edges = []
    if len(rest) >= 2 * quantiles:
        edges = sorted(set(float(x) for x in np.quantile(rest, np.linspace(0, 1, quantiles + 1)[1:-1])))
    h = bin_continuous(values, atoms, edges)
    return {"kind": kind, "n": int(len(values)), "atoms": atoms, "edges": edges, "counts": h,
            "quantiles": [float(x) for x in np.quantile(values, [0.01, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99])]}


def bin_continuous(values, atoms, edges):
    values = np.asarray(values, dtype=float)
    atom_mask = np.isin(values, atoms)
    counts = [int(np.sum(values == a)) for a in atoms]
    rest = values[~atom_mask]
    idx = np.searchsorted(np.asarray(edges), rest, side="right")
    counts += [int(x) for x in np.bincount(idx, minlength=len(edges) + 1)]
    return counts


def chi2_against_histogram(h, values):
    """Two-sample chi-squared homogeneity test of `values` against the exported histogram `h`.
    Categories of the reference with fewer than 10 draws are merged into their neighbour; values the
    reference never took form one more category (so a new value is evidence, not ignored)."""
    values = np.asarray(values, dtype=float)
    if h["kind"] in ("count", "category"):
        ref_v = np.asarray(h["values"])
        ref_c = np.asarray(h["counts"])
        lows = _bins_for(np.repeat(ref_v, ref_c))
        def binned(vals, counts=None):
            vals = np.asarray(vals)
            w = np.ones(len(vals)) if counts is None else np.asarray(counts)
            known = np.isin(vals, ref_v)
            idx = np.searchsorted(np.asarray(lows), vals[known], side="right") - 1
            idx = np.clip(idx, 0, len(lows) - 1)
            out = np.bincount(idx, weights=w[known], minlength=len(lows)).tolist()
            out.append(float(np.sum(w[~known])))
            return out
        a = binned(ref_v, ref_c)
        b = binned(values.astype(int))
    else:
        a = list(h["counts"]) + [0]
        b = bin_continuous(values, h["atoms"], h["edges"]) + [0]
        # values equal to no atom but at an atom of the other side fall in their quantile bin, fine.
    table = np.array([a, b], dtype=float)
    table = table[:, table.sum(axis=0) > 0]
    if table.shape[1] < 2:
        return 1.0  # one category on both sides: identical
    return float(stats.chi2_contingency(table, correction=False)[1])


def two_sample(kind, a, b):
    """KS for continuous samples, chi-squared (on the reference's bins) for counts and categories."""
    if kind == "continuous":
        if len(a) == 0 or len(b) == 0:
            return "KS", float("nan")
        return "KS", float(stats.ks_2samp(a, b).pvalue)
    return "chi2", chi2_against_histogram(histogram(kind, a), b)


def summary(kind, values):
    values = np.asarray(values, dtype=float)
    if len(values) == 0:
        return "-"
    if kind == "category":
        v, c = np.unique(values.astype(int), return_counts=True)
        return " ".join("%d:%.3f" % (x, n / len(values)) for x, n in zip(v, c))
    return "mean %.4g sd %.4g" % (values.mean(), values.std())
