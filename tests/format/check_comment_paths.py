#!/usr/bin/python3
"""Every repository path a comment or a Markdown document names exists (a moved or renamed file
leaves none behind).

    /usr/bin/python3 tests/format/check_comment_paths.py REPO

Looks at the comments of C++, protobuf, CMake, Python and shell files, and at every line of the
Markdown documents (README.md, docs/, bench/*/README.md): a word starting with one of
the top-level folders (master/, worker/, common/, proto/, deploy/, tests/, bench/, docs/) is a path
and must name a file or folder of the repository. `a/{b.h,c.h}` names both; a word with a
placeholder in capitals (RUN_DIR/, BUILD/...) or a glob is not checked beyond its fixed part, and
the programs of a build tree (master/evosig-master) are not in the repository. A shorter path
(moea/tournament.h) may be relative to the file's folder, its top-level folder, master/ or common/.
"""
import os
import re
import subprocess
import sys

TOP = ("master", "worker", "common", "proto", "deploy", "tests", "bench", "docs")
PATH = re.compile(r"(?<![\w./-])((?:%s)/[\w./{},*+-]*)" % "|".join(TOP))
# A shorter path to one of our files (moea/tournament.h), as comments inside master/ or common/ write them.
SHORT = re.compile(r"(?<![\w./<-])([a-z_]+/[\w/]*\w\.(?:h|cc|py|sh|proto))\b")  # not <system/header.h>
# Comments that cite the authors' code or another project name its files, not ours.
FOREIGN = re.compile(r"sferes|robdyn|nn2|DT-SUPG|GECCO16|gen_hnn|ODE's|odedevs|libzmq|pagmo|leveldb|mujoco", re.I)
SUFFIXES = {".h": "//", ".cc": "//", ".cpp": "//", ".hpp": "//", ".proto": "//", ".py": "#", ".sh": "#",
            ".txt": "#", ".sbatch": "#", ".textproto": "#", ".yaml": "#"}


def comments(path, marker):
    for number, line in enumerate(open(path, encoding="utf-8", errors="replace"), 1):
        at = line.find(marker)
        if at >= 0:
            yield number, line[at + len(marker):]


def markdown_lines(path):
    yield from enumerate(open(path, encoding="utf-8", errors="replace"), 1)


def expand(word):
    m = re.search(r"\{([^{}]*)\}", word)
    if not m:
        return [word]
    return [p for alt in m.group(1).split(",") for p in expand(word[:m.start()] + alt + word[m.end():])]


def fixed_part(path):
    """The part of the path before a placeholder (an all-capitals component) or a glob."""
    kept = []
    for part in path.split("/"):
        if not part or "*" in part or re.fullmatch(r"[A-Z][A-Z0-9_]*(\.\w+)?", part) or "NN" in part:
            break
        kept.append(part)
    return "/".join(kept)


def main():
    repo = sys.argv[1]
    files = subprocess.run(["git", "-C", repo, "ls-files"], capture_output=True, text=True, check=True).stdout.split()
    missing = []
    for f in files:
        marker = SUFFIXES.get(os.path.splitext(f)[1])
        if os.path.basename(f) == "CMakeLists.txt":
            marker = "#"
        is_doc = f.endswith(".md")
        if (marker is None and not is_doc) or f.startswith("tests/data/"):
            continue
        lines = markdown_lines(os.path.join(repo, f)) if is_doc else comments(os.path.join(repo, f), marker)
        for number, text in lines:
            if not is_doc and not FOREIGN.search(text):
                for word in SHORT.findall(text):
                    bases = ("", os.path.dirname(f), f.split("/")[0], "master", "common")
                    if word.split("/")[0] not in TOP and not any(
                            os.path.exists(os.path.join(repo, b, word)) for b in bases):
                        missing.append("%s:%d: %s" % (f, number, word))
            for word in PATH.findall(text):
                for path in expand(word.rstrip(".,:;)'\"`")):
                    path = re.sub(r":\d+(-\d+)?$", "", path).rstrip(".,:;)'\"`")
                    path = fixed_part(path)
                    if re.search(r"/evosig-(master|worker)$", path):
                        continue  # a program in a build tree (BUILD/master/evosig-master)
                    if path and not os.path.exists(os.path.join(repo, path)):
                        missing.append("%s:%d: %s" % (f, number, path))
    for m in missing:
        print("no such path:", m)
    print("%d comment path(s) that do not exist" % len(missing))
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
