#!/usr/bin/python3
"""master/report/paper_numbers.json holds the numbers docs/protocol.md §9 states, each one.

    /usr/bin/python3 tests/report/paper_numbers_test.py REPO

Reads §9's sentences with patterns of their own wording, so a number changed on either side (or a
sentence reworded so that its number is no longer found) fails, naming it.
"""
import json
import os
import re
import sys

NAMES = {"Direct": "direct", "CPG": "cpg", "CPG-f/b": "cpg-fb", "ANN": "ann", "SUPG": "supg"}
ENC = r"(Direct|CPG-f/b|CPG|ANN|SUPG)"
NUM = r"(\d+(?:\.\d+)?)"


def section9(repo):
    text = open(os.path.join(repo, "docs", "protocol.md"), encoding="utf-8").read()
    start = text.index("## 9. ")
    return " ".join(text[start:text.index("\n## 10.", start)].split())


def main():
    repo = sys.argv[1]
    paper = json.load(open(os.path.join(repo, "master", "report", "paper_numbers.json"), encoding="utf-8"))
    text = section9(repo)
    found = {}
    # "Direct 1.92 ± 0.19 m, CPG 1.79 ± 0.08, ..." (the displacement sentence)
    sentence = re.search(r"Forward displacement after 8000 generations.*?\[paper §6\.1\]", text).group(0)
    found["final_displacement"] = {NAMES[e]: [float(m), float(i)] for e, m, i in
                                   re.findall(ENC + r" " + NUM + r" ± " + NUM, sentence)}
    sentence = re.search(r"Median signature .*?\[paper §6\.2\]", text).group(0)
    found["signature_k1"] = {NAMES[e]: [float(d), float(f)] for e, d, f in
                             re.findall(ENC + r" " + NUM + r" %, " + NUM, sentence)}
    sentence = re.search(r"at the low intensity \(k = 0\.25\) the median gait diversity is already .*? for SUPG", text).group(0)
    found["f2_low_intensity"] = {"ann": float(re.search(NUM + r" for ANN", sentence).group(1)),
                                 "supg": float(re.search(NUM + r" for SUPG", sentence).group(1))}
    sentence = re.search(r"SUPG reached 85 % in " + NUM + ", " + NUM + " and " + NUM + " generations", text)
    found["supg_recovery_generations"] = {str(s): float(g) for s, g in zip((1, 2, 3), sentence.groups())}
    sentence = re.search(r"Gait frequency: .*?\[paper §5\.2, §6\.1\]", text).group(0)
    found["gait_frequency"] = {NAMES[e]: [float(m), float(i)] for e, m, i in
                               re.findall(ENC + r" " + NUM + r" ± " + NUM + r" Hz", sentence)}
    fixed = re.search(r'the CPGs "prefixed at (\d+) Hz"', sentence)

    failures = []
    for key, values in found.items():
        held = {k: (list(map(float, v)) if isinstance(v, list) else float(v)) for k, v in paper[key]["values"].items()}
        if held != values:
            failures.append("%s: paper_numbers.json has %s, docs/protocol.md §9 says %s" % (key, held, values))
    if not fixed or any(hz != int(fixed.group(1)) for hz in paper["gait_frequency"]["fixed"].values()):
        failures.append("gait_frequency.fixed: %s, §9: %s" % (paper["gait_frequency"]["fixed"], fixed and fixed.group(0)))
    expected_counts = {"final_displacement": 5, "signature_k1": 5, "f2_low_intensity": 2,
                       "supg_recovery_generations": 3, "gait_frequency": 2}
    for key, n in expected_counts.items():
        if len(found[key]) != n:
            failures.append("%s: %d numbers read from §9, %d expected (reworded?)" % (key, len(found[key]), n))
    for f in failures:
        print("FAIL:", f)
    print("paper numbers: %d group(s) checked, %d failure(s)" % (len(found) + 1, len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
