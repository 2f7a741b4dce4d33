"""HTML pieces of the report: escaping, number formats, tables, notes, the page's styles and the
SURROGATE title and banner. Standard library only.
"""

import html
import math

# ---------------------------------------------------------------------------------------------
# HTML pieces


def esc(text):
    return html.escape(str(text), quote=True)


def fmt(value, digits=3):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    return f"{value:.{digits}g}"


def fmt_p(p):
    if math.isnan(p):
        return "–"
    if p < 1e-3:
        return f"{p:.1e}".replace("e-0", "e-").replace("e-", " × 10<sup>−") + "</sup>"
    return f"{p:.4f}"


def missing(text):
    return f'<p class="missing">{esc(text)}</p>\n'


def table(headers, rows, cls=""):
    out = [f'<table class="{cls}">' if cls else "<table>", "<thead><tr>"]
    out += [f"<th>{h}</th>" for h in headers]
    out.append("</tr></thead><tbody>")
    for row in rows:
        out.append("<tr>" + "".join(f"<td>{c}</td>" for c in row) + "</tr>")
    out.append("</tbody></table>\n")
    return "".join(out)


# ---------------------------------------------------------------------------------------------
# SURROGATE runs (rehearsals, common/eval/surrogate.h): every result is a hash of a genome, not
# physics. The page says so in its title, in a banner, and on every figure (stamp and caption).

SURROGATE = "SURROGATE"


def surrogate_title(text, surrogate):
    return f"{SURROGATE} — {text}" if surrogate else text


def surrogate_banner():
    return (f'<p class="banner"><b>{SURROGATE} run</b>: every number and figure on this page comes '
            f'from the surrogate evaluation (a deterministic hash of each genome, used to rehearse a '
            f'run\'s scale), not from physics. Nothing here is a result about hexapods.</p>\n')


REPLAY_CSS = """
#replays { display: flex; flex-wrap: wrap; gap: 1em; }
.replay { border: 1px solid #ccc; padding: .5em; width: 700px; }
.replay h4 { margin: 0 0 .3em; }
.replay-body { display: flex; gap: .8em; }
.replay-canvas { background: #dde6ee; width: 480px; height: 300px; }
.replay-side { font-size: .85em; }
.replay-numbers dt { color: #666; } .replay-numbers dd { margin: 0 0 .4em; font-weight: bold; }
.replay-controls { display: flex; align-items: center; gap: .6em; margin: .3em 0; font-size: .85em; }
.replay-scrub { width: 260px; }
.replay-gait { display: block; width: 480px; height: 78px; }
"""

CSS = """
body { font-family: sans-serif; max-width: 1150px; margin: 2em auto; color: #222; }
h1 { font-size: 1.6em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: .2em; margin-top: 2em; }
table { border-collapse: collapse; margin: .6em 0 1.2em; font-size: .86em; }
th, td { border: 1px solid #ccc; padding: .25em .6em; text-align: right; }
th { background: #f2f2f2; } td:first-child, th:first-child { text-align: left; }
table.agreement td:nth-child(2) { text-align: left; }
table.headline .paper { color: #777; font-size: .9em; }
ul.readings { font-size: .92em; } details.config summary { cursor: pointer; font-weight: bold; }
pre { background: #f7f7f7; padding: .8em; overflow-x: auto; font-size: .85em; }
figure { margin: 1em 0; } figure img { max-width: 100%; }
figcaption { font-size: .85em; color: #555; }
.missing { background: #fff4e0; border-left: 4px solid #f0a030; padding: .4em .8em; }
.banner { background: #fde8e8; border-left: 4px solid #d04040; padding: .6em 1em; }
.partial { background: #e8f0fd; border-left: 4px solid #4070d0; padding: .6em 1em; }
.ok { color: #217a21; } .off { color: #b03030; } .tools { font-size: .85em; color: #555; }
"""
