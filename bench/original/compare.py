#!/usr/bin/python3
"""Fidelity check of evosig's SUPG evaluation against the authors' original code.

  /usr/bin/python3 bench/original/compare.py [--work DIR] [--genomes N] [--time EVALS]

Steps (each reuses what an earlier run left in the work dir, default /tmp/evosig-original):
  1. genomes: N random SUPG genomes (evosig-worker eval --random-genome --seed 1..N) plus the
     champions of a small SUPG-only evolution (evosig-master run, fixed seed; see EVOLVE_CONFIG),
     so the set is recreated exactly from seeds. Weights are rounded to what a sferes2 EvoFloat gene
     develops into (float32 of g*4-2), written back as JSON for evosig and as text for the driver.
  2. the original: bin/original-driver (built by build_original.sh) evaluates every genome and dumps
     per control step torso position, contacts and joint targets.
  3. evosig: evosig-worker eval --genome G --trace T --settings S for each genome.
  4. the tables: per genome and summarised, for two pairings:
       default:        original unmodified          vs evosig with its default settings
       current-angle:  original, servo reads the current hinge angle  vs  evosig servo_angle: SERVO_ANGLE_CURRENT
  With --time EVALS, also times both evaluation loops on the same genomes (see time_both).

Metrics: torso path divergence = max over the control steps both ran of the distance between the two
torso positions at the same instant; final displacement difference = |y_orig - y_evosig| when both
are alive; contact agreement = % equal entries of the 6-leg gait matrix over the rows both recorded;
dead agreement; walker = alive in the original with y > 0.3 m.
"""
import argparse
import base64
import json
import os
import shutil
import statistics
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))

EVOLVE_CONFIG = """preset: "demo"
name: "fidelity-walkers"
seed: 2015
encodings: ENCODING_SUPG
replicates: 10
evolution { population_size: 32 generations: 50 }
signature { enabled: false }
recovery { enabled: false }
"""

ACTIVATIONS = {"ACTIVATION_SINE": 0, "ACTIVATION_SIGMOID": 1, "ACTIVATION_GAUSSIAN": 2,
               "ACTIVATION_LINEAR": 3, "ACTIVATION_TANH_SINE": 4}
ACTIVATION_BY_NUMBER = {1: 0, 2: 1, 3: 2, 4: 3, 5: 4}  # evosig enum value -> af_cppn.hpp value
ROLES = {"NEURON_ROLE_INPUT": "input", "NEURON_ROLE_HIDDEN": "hidden", "NEURON_ROLE_OUTPUT": "output",
         1: "input", 2: "hidden", 3: "output"}

PAIRINGS = [
    # name, original binary, evosig settings (text format)
    ("default", "original-driver", ""),
    ("current-angle", "original-driver-current-angle", "servo_angle: SERVO_ANGLE_CURRENT\n"),
    # evosig as it was before it followed the authors' code (every fidelity option off), against the
    # unmodified original: what the fidelity work changed.
    ("before-fidelity", "original-driver",
     "servo_angle: SERVO_ANGLE_CURRENT\ncontact_rows: CONTACT_ROWS_AFTER_STEP\nstop_at_death: false\n"
     "flip_check_steps: 0\nsettle_drift_check: SETTLE_DRIFT_EVERY_STEP\ncontroller_warmup_call: false\n"
     "start_at_rest: false\n"),
]
WALKER_Y = 0.3


def run(cmd, **kw):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)
    if r.returncode != 0:
        raise RuntimeError("%s failed (%d):\n%s" % (" ".join(cmd), r.returncode, r.stderr[-3000:]))
    return r.stdout


# ---- genomes --------------------------------------------------------------------------------------
def developed_weight(w):
    """The float32 a sferes2 EvoFloat gene develops into when the driver sets it for weight w:
    g = float((w + 2) / 4), then phen::Parameters::develop: g * (2 - -2) + -2 in float."""
    g = np.float32((w + 2.0) / 4.0)
    return float(np.float32(np.float32(g * np.float32(4.0)) + np.float32(-2.0)))


def round_weight(w):
    for _ in range(8):
        d = developed_weight(w)
        if d == w:
            return w
        w = d
    raise ValueError("weight %r does not settle" % w)


def activation_of(n):
    a = n.get("activation", "ACTIVATION_UNSPECIFIED")
    return ACTIVATIONS.get(a) if isinstance(a, str) else ACTIVATION_BY_NUMBER.get(a)


def to_text(name, genome):
    cppn = genome["cppn"]
    lines = ["genome %s" % name]
    for n in cppn["neurons"]:
        role = ROLES[n.get("role")]
        act = "-" if role == "input" else str(activation_of(n))
        lines.append("neuron %d %s %s" % (n.get("id", 0), role, act))
    for c in cppn.get("connections", []):
        lines.append("connection %d %d %s" % (c.get("source", 0), c.get("target", 0), float(c.get("weight", 0.0)).hex()))
    lines.append("end")
    return "\n".join(lines) + "\n"


def rounded(genome):
    g = json.loads(json.dumps(genome))
    for c in g["cppn"].get("connections", []):
        c["weight"] = round_weight(float(c.get("weight", 0.0)))
    return g


def make_genomes(args):
    gdir = os.path.join(args.work, "genomes")
    raw = os.path.join(gdir, "raw")
    os.makedirs(raw, exist_ok=True)
    worker = os.path.join(args.evosig_build, "worker", "evosig-worker")
    master = os.path.join(args.evosig_build, "master", "evosig-master")
    for seed in range(1, args.genomes + 1):
        path = os.path.join(raw, "random%03d.json" % seed)
        if not os.path.exists(path):
            run([worker, "eval", "--encoding", "supg", "--random-genome", "--seed", str(seed), "--save-genome", path])
    evolve = os.path.join(gdir, "evolve")
    champions = os.path.join(evolve, "results", "champions")
    if args.walkers and not (os.path.isdir(champions) and os.listdir(champions)):
        with open(os.path.join(gdir, "evolve.textproto"), "w") as f:
            f.write(EVOLVE_CONFIG)
        shutil.rmtree(evolve, ignore_errors=True)
        print("evolving SUPG walkers (%s) ..." % os.path.join(gdir, "evolve.textproto"), flush=True)
        run([master, "run", "--config", os.path.join(gdir, "evolve.textproto"), "--out", evolve,
             "--local-workers", "2"])
    if args.walkers:
        for f in sorted(os.listdir(champions)):
            if f.endswith(".json"):
                with open(os.path.join(champions, f)) as fh:
                    doc = json.load(fh)
                genome = doc.get("genome", doc)
                if genome.get("encoding") == "ENCODING_SUPG":
                    with open(os.path.join(raw, "champion_" + f.replace(".genome.json", ".json")), "w") as out:
                        json.dump(genome, out, indent=1)
    names = []
    for f in sorted(os.listdir(raw)):
        if not f.endswith(".json"):
            continue
        name = f[:-5]
        with open(os.path.join(raw, f)) as fh:
            genome = rounded(json.load(fh))
        with open(os.path.join(gdir, name + ".json"), "w") as out:
            json.dump(genome, out, indent=1)
        with open(os.path.join(gdir, name + ".txt"), "w") as out:
            out.write(to_text(name, genome))
        names.append(name)
    return gdir, names


# ---- reading both sides ---------------------------------------------------------------------------
def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [line.strip().split(",") for line in f if line.strip()]
    cols = {h: i for i, h in enumerate(header)}
    data = np.array([[float(v) for v in r] for r in rows]) if rows else np.zeros((0, len(header)))
    return cols, data


def gait_from_result(res):
    rows = int(res.get("contact_rows", 0))
    legs = int(res.get("contact_legs", 6))
    recorded = int(res.get("contact_rows_recorded", rows))
    bits = np.unpackbits(np.frombuffer(base64.b64decode(res.get("contacts", "")), dtype=np.uint8), bitorder="little")
    m = bits[: rows * legs].reshape(rows, legs)
    return m[:recorded]


def run_original(args, binary, gdir, names, out):
    os.makedirs(out, exist_ok=True)
    exe = os.path.join(args.work, "bin", binary)
    text = run([exe, "--dump", out] + [os.path.join(gdir, n + ".txt") for n in names])
    lines = [json.loads(l) for l in text.splitlines() if l.strip()]
    drop = lines[0]["drop"]
    results = {l["name"]: l for l in lines[1:]}
    return drop, results


def run_evosig(args, settings_text, gdir, names, out):
    os.makedirs(out, exist_ok=True)
    worker = os.path.join(args.evosig_build, "worker", "evosig-worker")
    settings = os.path.join(out, "settings.textproto")
    with open(settings, "w") as f:
        f.write(settings_text)
    results = {}
    for n in names:
        text = run([worker, "eval", "--genome", os.path.join(gdir, n + ".json"), "--trace",
                    os.path.join(out, n + ".csv"), "--settings", settings])
        results[n] = json.loads(text)
    return results


def compare_one(name, orig, evo, odump, edump):
    oc, od = read_csv(odump)
    ec, ed = read_csv(edump)
    # The original's row k is the state before physics step k; evosig's trace row k is after it.
    n = min(len(od) - 1, len(ed))
    opos = od[1:n + 1, [oc["torso_x"], oc["torso_y"], oc["torso_z"]]] if n > 0 else np.zeros((0, 3))
    epos = ed[:n, [ec["torso_x"], ec["torso_y"], ec["torso_z"]]] if n > 0 else np.zeros((0, 3))
    dist = np.linalg.norm(opos - epos, axis=1) if n > 0 else np.zeros(0)
    path_div = float(dist.max()) if n > 0 else float("nan")
    first_1mm = int(np.argmax(dist > 1e-3)) + 1 if (n > 0 and (dist > 1e-3).any()) else None
    tcols = ["target_leg%d_s%d" % (l, j) for l in range(6) for j in (1, 2, 3)]
    m = min(len(od), len(ed))
    tdiff = float(np.abs(od[:m, [oc[c] for c in tcols]] - ed[:m, [ec[c] for c in tcols]]).max()) if m else float("nan")
    ogait = od[:, [oc["contact_leg%d" % l] for l in range(6)]].astype(int)
    egait = gait_from_result(evo)
    rows = min(len(ogait), len(egait))
    eq = (ogait[:rows] == egait[:rows])
    agree = 100.0 * eq.mean() if rows else float("nan")
    first_gait = int(np.argmax(~eq.all(axis=1))) if rows and not eq.all() else None
    both_alive = not orig["dead"] and not evo.get("dead", False)
    return {
        "name": name,
        "orig_dead": orig["dead"], "evo_dead": bool(evo.get("dead", False)),
        "evo_reason": evo.get("death_reason", "DEATH_REASON_NONE").replace("DEATH_REASON_", ""),
        "orig_y": orig["y"], "evo_y": evo.get("y", 0.0),
        "dy": abs(orig["y"] - evo.get("y", 0.0)) if both_alive else None,
        "path": path_div, "first_1mm": first_1mm, "target": tdiff,
        "contact": agree, "first_gait": first_gait, "rows": rows,
        "orig_rows": len(ogait), "evo_rows": len(egait),
        "walker": (not orig["dead"]) and orig["y"] > WALKER_Y,
        "dead_agree": orig["dead"] == bool(evo.get("dead", False)),
    }


def fmt(v, spec):
    return "-" if v is None or (isinstance(v, float) and v != v) else format(v, spec)


def print_table(title, rows, drop):
    print("\n== %s ==  (original drop: %d steps of 1 ms, stabilized %s)" % (title, drop["steps"], drop["stabilized"]))
    print("%-22s %6s %9s %9s %10s %10s %7s %9s %8s %6s %5s" % (
        "genome", "walker", "y orig", "y evosig", "|dy| m", "path m", "1mm@", "contact%", "1st gait", "dead", "agree"))
    for r in rows:
        dead = ("D" if r["orig_dead"] else "-") + "/" + ("D" if r["evo_dead"] else "-")
        print("%-22s %6s %9.4f %9.4f %10s %10s %7s %9.2f %8s %6s %5s" % (
            r["name"], "yes" if r["walker"] else "", r["orig_y"], r["evo_y"], fmt(r["dy"], ".2e"),
            fmt(r["path"], ".2e"), fmt(r["first_1mm"], "d"), r["contact"], fmt(r["first_gait"], "d"), dead,
            "yes" if r["dead_agree"] else "NO"))
    dys = [r["dy"] for r in rows if r["dy"] is not None]
    paths = [r["path"] for r in rows if r["path"] == r["path"]]
    contacts = [r["contact"] for r in rows if r["contact"] == r["contact"]]
    walkers = [r for r in rows if r["walker"]]
    wdys = [r["dy"] for r in walkers if r["dy"] is not None]
    summary = {
        "genomes": len(rows), "walkers": len(walkers),
        "median_dy": statistics.median(dys) if dys else None, "max_dy": max(dys) if dys else None,
        "median_dy_walkers": statistics.median(wdys) if wdys else None, "max_dy_walkers": max(wdys) if wdys else None,
        "median_path": statistics.median(paths) if paths else None, "max_path": max(paths) if paths else None,
        "median_contact": statistics.median(contacts) if contacts else None,
        "min_contact": min(contacts) if contacts else None,
        "mean_contact": statistics.mean(contacts) if contacts else None,
        "dead_agreement": 100.0 * sum(r["dead_agree"] for r in rows) / len(rows) if rows else None,
        "identical_gaits": sum(1 for r in rows if r["first_gait"] is None),
    }
    print("summary: %d genomes (%d walkers > %.1f m); |dy| median %s max %s (walkers: median %s max %s); "
          "path divergence median %s max %s; contact agreement median %s%% mean %s%% min %s%%; "
          "identical gait matrices %d/%d; dead agreement %s%%" % (
              summary["genomes"], summary["walkers"], WALKER_Y, fmt(summary["median_dy"], ".2e"),
              fmt(summary["max_dy"], ".2e"), fmt(summary["median_dy_walkers"], ".2e"),
              fmt(summary["max_dy_walkers"], ".2e"), fmt(summary["median_path"], ".2e"),
              fmt(summary["max_path"], ".2e"), fmt(summary["median_contact"], ".2f"),
              fmt(summary["mean_contact"], ".2f"), fmt(summary["min_contact"], ".2f"),
              summary["identical_gaits"], summary["genomes"], fmt(summary["dead_agreement"], ".1f")))
    ok = (summary["median_dy"] is not None and summary["median_dy"] < 1e-3 and
          summary["median_contact"] is not None and summary["median_contact"] >= 99.0 and
          len(rows) >= 40 and summary["walkers"] > 0)
    print("target (>= 40 genomes incl. walkers, median |dy| < 1 mm, median contact agreement >= 99 %%): %s" %
          ("met" if ok else "NOT met"))
    return summary


# ---- timing ---------------------------------------------------------------------------------------
def time_both(args, gdir, names):
    """Alternates A/B rounds, each process pinned to core 0; each side times only its evaluation loop
    (no process start, no dumps): original-driver --time N and evosig-eval-bench --genome-files."""
    texts = [os.path.join(gdir, n + ".txt") for n in names]
    jsons = [os.path.join(gdir, n + ".json") for n in names]
    bench = os.path.join(args.evosig_build, "bench", "evosig-eval-bench")
    sides = [
        ("original (release flags)", [os.path.join(args.work, "bin", "original-driver-release"), "--time", str(args.time)] + texts),
        ("original (fidelity build, -O2)", [os.path.join(args.work, "bin", "original-driver"), "--time", str(args.time)] + texts),
        ("evosig", [bench, "--repeat", str(args.time), "--genome-files"] + jsons),
    ]
    pin = ["taskset", "-c", "0"] if shutil.which("taskset") else []
    results = {s[0]: [] for s in sides}
    for r in range(args.rounds):
        for label, cmd in sides:
            out = run(pin + cmd)
            ms = json.loads(out.strip().splitlines()[-1])["ms_per_evaluation"]
            results[label].append(ms)
            print("round %d  %-32s %8.2f ms/eval" % (r + 1, label, ms), flush=True)
    med = {k: statistics.median(v) for k, v in results.items()}
    print("\n== timing: %d genomes x %d evaluations per round, %d rounds, pinned to core 0 ==" % (
        len(names), args.time, args.rounds))
    for label, _ in sides:
        print("%-32s median %8.2f ms/eval  (rounds: %s)" % (label, med[label], ", ".join("%.2f" % v for v in results[label])))
    print("ratio original (release) / evosig: %.2f" % (med["original (release flags)"] / med["evosig"]))
    print("ratio original (fidelity) / evosig: %.2f" % (med["original (fidelity build, -O2)"] / med["evosig"]))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--work", default=os.environ.get("EVOSIG_ORIGINAL_WORK", "/tmp/evosig-original"))
    p.add_argument("--evosig-build", default=os.path.join(REPO, "build-fidelity"))
    p.add_argument("--genomes", type=int, default=40, help="random SUPG genomes (seeds 1..N)")
    p.add_argument("--no-walkers", dest="walkers", action="store_false", help="skip the evolved champions")
    p.add_argument("--pairing", choices=[x[0] for x in PAIRINGS], action="append",
                   help="only these pairings (default: all)")
    p.add_argument("--time", type=int, default=0, metavar="EVALS", help="also time: evaluations per genome per round")
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--only-time", action="store_true", help="skip the comparison, only time")
    p.add_argument("--json", help="write the per-genome rows and summaries here")
    args = p.parse_args()
    args.work = os.path.abspath(args.work)

    gdir, names = make_genomes(args)
    print("%d genomes in %s" % (len(names), gdir))
    report = {}
    for pname, binary, settings in PAIRINGS:
        if (args.pairing and pname not in args.pairing) or args.only_time:
            continue
        out = os.path.join(args.work, "runs", pname)
        try:
            evo = run_evosig(args, settings, gdir, names, os.path.join(out, "evosig"))
        except RuntimeError as e:
            print("\n== %s ==  evosig cannot run it: %s" % (pname, str(e).strip().splitlines()[-1]))
            continue
        drop, orig = run_original(args, binary, gdir, names, os.path.join(out, "original"))
        rows = [compare_one(n, orig[n], evo[n], os.path.join(out, "original", n + ".csv"),
                            os.path.join(out, "evosig", n + ".csv")) for n in names]
        summary = print_table("%s: %s vs evosig %s" % (pname, binary, settings.strip() or "(defaults)"), rows, drop)
        report[pname] = {"drop": drop, "summary": summary, "rows": rows,
                         "original": orig, "evosig_settings": settings}
    if args.json:
        with open(args.json, "w") as f:
            json.dump(report, f, indent=1)
    if args.time:
        time_both(args, gdir, names)


if __name__ == "__main__":
    main()
