"""Section 3: the experiment's scale (evaluations per encoding) and its signature mutants.
"""

from report_reading import label, num, ordered
from report_html import missing, table


def scale_section(run):
    out = []
    if run.scale:
        rows = []
        total = 0.0
        for r in run.scale:
            gens = (r["last_generation_min"] if r["last_generation_min"] == r["last_generation_max"]
                    else f"{r['last_generation_min']}–{r['last_generation_max']}")
            total += num(r["evaluations"])
            rows.append([label(r["encoding"]), r["replicates"], gens, f"{num(r['evaluations']):,.0f}"])
        rows.append(["<b>all</b>", "", "", f"<b>{total:,.0f}</b>"])
        out.append("<h3>Scale (from evolution.csv)</h3>\n" +
                   table(["Encoding", "Replicates", "Last generation", "Evolution evaluations"], rows))
    else:
        out.append(missing("results/stats/scale.csv is absent (evolution did not run)."))
    if run.beneficial:
        counts = {}
        for r in run.beneficial:
            key = (r["encoding"], num(r["intensity"]))
            c = counts.setdefault(key, [0, 0, 0])
            c[0] += 1
            c[1] += int(r["mutants"])
            c[2] += int(r["dead"])
        rows = [[label(e), format(k, "g"), c[0], c[1], c[2]]
                for (e, k), c in sorted(counts.items(),
                                        key=lambda kv: (ordered([x[0] for x in counts]).index(kv[0][0]), kv[0][1]))]
        out.append("<h3>Signature mutants (from signature.csv)</h3>\n" +
                   table(["Encoding", "Intensity k", "Champions", "Mutants", "Dead mutants"], rows))
    return "".join(out)
