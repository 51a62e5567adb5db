#!/usr/bin/env python3
"""How many translation units include each header, directly or through others.

Usage: scripts/include_reach.py [HEADER ...]   (from the top of the source tree)
Walks the #include lines of every .cpp under the tree (build trees skipped),
resolving quoted and angled names against the file's folder and the project's
include folders; a name not found there is a system header, counted as <name>.
With arguments, lists the TUs that reach each HEADER (e.g. '<CLI/CLI.hpp>').
Used for docs/performance.md, "CI time". Conditional includes are counted as
if taken, so the counts are an upper bound.
"""
import collections
import os
import re
import sys

ROOT = os.getcwd()
INCLUDE_DIRS = [ROOT, os.path.join(ROOT, "include"), os.path.join(ROOT, "tests", "cli"),
                os.path.join(ROOT, "tests", "reference"), os.path.join(ROOT, "core", "rail", "listing")]
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)
direct_cache = {}


def direct(path):
    if path not in direct_cache:
        try:
            text = open(path, errors="replace").read()
        except OSError:
            text = ""
        found = []
        for name in INCLUDE.findall(text):
            for d in [os.path.dirname(path)] + INCLUDE_DIRS:
                candidate = os.path.normpath(os.path.join(d, name))
                if os.path.isfile(candidate):
                    found.append(candidate)
                    break
            else:
                found.append("<" + name + ">")
        direct_cache[path] = found
    return direct_cache[path]


def closure(path):
    seen, todo = set(), [path]
    while todo:
        for h in direct(todo.pop()):
            if h not in seen:
                seen.add(h)
                if not h.startswith("<"):
                    todo.append(h)
    return seen


def main():
    tus = []
    for d, dirs, files in os.walk(ROOT):
        dirs[:] = [x for x in dirs if not x.startswith("build") and not x.startswith(".")]
        tus += [os.path.join(d, f) for f in files if f.endswith(".cpp")]
    reach = {t: closure(t) for t in tus}
    if len(sys.argv) > 1:
        for header in sys.argv[1:]:
            users = sorted(os.path.relpath(t, ROOT) for t in tus if header in reach[t])
            print(f"{header}: {len(users)} of {len(tus)} TUs")
            for u in users:
                print("  " + u)
        return
    count = collections.Counter(h for t in tus for h in reach[t])
    print(f"{len(tus)} TUs")
    for h, n in count.most_common(40):
        print(n, h if h.startswith("<") else os.path.relpath(h, ROOT))


if __name__ == "__main__":
    main()
