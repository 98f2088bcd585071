#!/usr/bin/python3
"""Includes point down: every file under src/stwo belongs to exactly one layer
(build/layers.txt, written by cmake/layers.cmake), and includes only headers of
its own layer or of the layers it uses, directly or through them.

usage: check_layers.py LAYERS_TXT SOURCE_ROOT   (exit 1 with one line per breach)
"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"(stwo/[^"]+)"', re.M)


def read_layers(path):
    layers = {}
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            name, uses, files = line.rstrip("\n").split("|")
            layers[name] = (set(filter(None, uses.split(";"))), list(filter(None, files.split(";"))))
    return layers


def closure(layers, name, seen=None):
    seen = set() if seen is None else seen
    for dep in layers[name][0]:
        if dep not in seen:
            seen.add(dep)
            closure(layers, dep, seen)
    return seen


def main(layers_txt, root):
    layers = read_layers(layers_txt)
    owner, problems = {}, []
    for name, (_, files) in layers.items():
        for f in files:
            if f in owner:
                problems.append(f"{f}: listed by {owner[f]} and {name}")
            owner[f] = name
    for dirpath, _, names in os.walk(os.path.join(root, "src", "stwo")):
        for n in names:
            rel = os.path.relpath(os.path.join(dirpath, n), root)
            if n.endswith((".cpp", ".hpp")) and rel not in owner:
                problems.append(f"{rel}: in no layer (list it in CMakeLists.txt)")
    for f, name in sorted(owner.items()):
        allowed = closure(layers, name) | {name}
        with open(os.path.join(root, f)) as src:
            text = src.read()
        for inc in INCLUDE.findall(text):
            target = owner.get(os.path.join("src", inc))
            if target is None:
                continue  # generated (report_assets.hpp) or outside src/stwo
            if target not in allowed:
                problems.append(f"{f}: includes {inc} of {target}, which {name} does not use "
                                f"(it uses {', '.join(sorted(allowed - {name})) or 'nothing'})")
    for p in problems:
        print("layers: " + p)
    print(f"layers: {len(owner)} files in {len(layers)} layers, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
