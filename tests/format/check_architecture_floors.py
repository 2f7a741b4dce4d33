#!/usr/bin/python3
"""docs/architecture.md's "rooms by floor" block is the include graph between folders as it is.

    /usr/bin/python3 tests/format/check_architecture_floors.py REPO           check (exit 1 if stale)
    /usr/bin/python3 tests/format/check_architecture_floors.py REPO --write   rewrite the block

A room is a folder of C++ code (proto, common/X, worker, master/X; master's main.cc is the room
"master"); room A uses room B when a file of A includes one of B. A room's floor is one above the
highest floor it uses, so every arrow runs down; a cycle between rooms is an error by itself.
It also checks that each room's code is in the namespace named after its folder, evosig::<room>
(common/sim -> evosig::sim, master/jobs -> evosig::jobs, worker -> evosig::worker), so a
qualified name says where to look; a room may nest namespaces inside its own.
"""
import os
import re
import subprocess
import sys

BEGIN = "<!-- rooms by floor: made by tests/format/check_architecture_floors.py --write; checked by CTest -->"
END = "<!-- end of rooms by floor -->"
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def room_of(path):
    parts = path.split("/")
    if parts[0] == "proto":
        return "proto"
    if parts[0] == "worker":
        return "worker"
    if parts[0] in ("common", "master"):
        return "/".join(parts[:2]) if len(parts) > 2 else parts[0]
    return None


def code_files(repo):
    return subprocess.run(["git", "-C", repo, "ls-files", "proto", "common", "worker", "master"],
                          capture_output=True, text=True, check=True).stdout.split()


def graph(repo, files):
    uses = {}
    for f in files:
        room = room_of(f)
        if room is None or not f.endswith((".h", ".cc", ".cpp", ".proto")):
            continue
        uses.setdefault(room, set())
        for line in open(os.path.join(repo, f), encoding="utf-8", errors="replace"):
            m = INCLUDE.match(line) or re.match(r'^import "([^"]+)"', line)
            if m:
                target = m.group(1) if "/" in m.group(1) else "proto/" + m.group(1)
                other = room_of(target)
                if other and other != room:
                    uses[room].add(other)
    return uses


NAMESPACE = re.compile(r'^namespace (evosig(?:::\w+)*) \{')


def misplaced_namespaces(repo, files):
    wrong = []
    for f in files:
        room = room_of(f)
        if room in (None, "master", "proto") or not f.endswith((".h", ".cc")):
            continue
        wanted = "evosig::" + room.split("/")[-1]
        for number, line in enumerate(open(os.path.join(repo, f), encoding="utf-8", errors="replace"), 1):
            m = NAMESPACE.match(line)
            if m and m.group(1) != wanted and not m.group(1).startswith(wanted + "::"):
                wrong.append("%s:%d: namespace %s, not %s" % (f, number, m.group(1), wanted))
    return wrong


def floors(uses):
    floor, visiting = {}, set()

    def visit(room, path):
        if room in floor:
            return floor[room]
        if room in visiting:
            raise SystemExit("a cycle between rooms: " + " -> ".join(path + [room]))
        visiting.add(room)
        floor[room] = 1 + max((visit(r, path + [room]) for r in uses.get(room, ())), default=0)
        visiting.discard(room)
        return floor[room]

    for room in uses:
        visit(room, [])
    return floor


def block(repo, files):
    uses = graph(repo, files)
    floor = floors(uses)
    lines = ["```"]
    for f in sorted(set(floor.values()), reverse=True):
        for room in sorted(r for r in floor if floor[r] == f):
            deps = ", ".join(sorted(uses[room], key=lambda r: (-floor[r], r)))
            lines.append("floor %2d  %-18s %s" % (f, room, ("-> " + deps) if deps else ""))
    lines.append("```")
    return "\n".join(line.rstrip() for line in lines)


def main():
    repo = sys.argv[1]
    doc_path = os.path.join(repo, "docs", "architecture.md")
    doc = open(doc_path).read()
    if BEGIN not in doc or END not in doc:
        print("docs/architecture.md has no rooms-by-floor block (%s ... %s)" % (BEGIN, END))
        return 1
    head, rest = doc.split(BEGIN, 1)
    current, tail = rest.split(END, 1)
    files = code_files(repo)
    wrong = misplaced_namespaces(repo, files)
    if wrong:
        print("code outside its room's namespace:\n" + "\n".join(wrong))
        return 1
    wanted = block(repo, files)
    if "--write" in sys.argv[2:]:
        open(doc_path, "w").write(head + BEGIN + "\n" + wanted + "\n" + END + tail)
        print(wanted)
        return 0
    if current.strip() != wanted.strip():
        print("docs/architecture.md's rooms by floor are stale; the tree gives:\n" + wanted)
        print("(rewrite with: /usr/bin/python3 tests/format/check_architecture_floors.py . --write)")
        return 1
    print("rooms by floor: as in the tree; every room's code in evosig::<room>")
    return 0


if __name__ == "__main__":
    sys.exit(main())
