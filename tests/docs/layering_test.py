"""The layering rule of docs/architecture.md: a folder of engine/ (or python/)
includes only folders of lower layers, as the doc's ```layers block lists
them. Fails naming each include that points up or sideways, and each folder
the block does not place.

    python3 tests/docs/layering_test.py SOURCE_DIR
"""
import os
import re
import sys

root = sys.argv[1] if len(sys.argv) > 1 else "."
doc = open(os.path.join(root, "docs", "architecture.md"), encoding="utf-8").read()
block = re.search(r"```layers\n(.*?)```", doc, re.S)
if not block:
    sys.exit("layering_test: docs/architecture.md has no ```layers block")
layer = {}
for line in block.group(1).splitlines():
    number, names = line.split(":")
    for name in names.split():
        layer[name] = int(number)

folders = {f: os.path.join(root, "engine", f) for f in os.listdir(os.path.join(root, "engine"))
           if os.path.isdir(os.path.join(root, "engine", f))}
folders["python"] = os.path.join(root, "python")
include = re.compile(r'^\s*#\s*include\s+"(engine/([a-z_]+)|python)/')
problems = []
for name, path in sorted(folders.items()):
    if name not in layer:
        problems.append(f"{name}/: not in docs/architecture.md's layers")
        continue
    for dirpath, _, files in os.walk(path):
        for f in files:
            if not f.endswith((".h", ".cpp")):
                continue
            file = os.path.join(dirpath, f)
            for n, text in enumerate(open(file, encoding="utf-8"), 1):
                m = include.match(text)
                if not m:
                    continue
                target = m.group(2) or "python"
                if target == name:
                    continue
                if target not in layer or layer[target] >= layer[name]:
                    problems.append(f"{os.path.relpath(file, root)}:{n}: {name} (layer {layer[name]}) "
                                    f"includes {target} (layer {layer.get(target, '?')})")
for p in problems:
    print("layering_test:", p)
if problems:
    sys.exit(1)
print(f"layering_test: {len(folders)} folders, every include points down")
