"""The layering rules of docs/architecture.md: a folder of engine/ (or
python/) includes only folders of lower layers, as the doc's ```layers
block lists them; opt/ and search/ read of spec/ only their own settings
headers; and the store owns the schema: no SQL statement, no
Statement and no Select() outside engine/store/, and no run-status or
start-origin literal outside engine/result/ and engine/store/. Fails naming each include
that points up or sideways, each folder the block does not place, and each
line of SQL elsewhere.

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
def source_lines(path):
    """(file, line number, text) of every line of the .h and .cpp files under path."""
    for dirpath, _, files in os.walk(path):
        for f in sorted(files):
            if f.endswith((".h", ".cpp")):
                file = os.path.join(dirpath, f)
                for n, text in enumerate(open(file, encoding="utf-8"), 1):
                    yield file, n, text


for name, path in sorted(folders.items()):
    if name not in layer:
        problems.append(f"{name}/: not in docs/architecture.md's layers")
        continue
    for file, n, text in source_lines(path):
        m = include.match(text)
        if not m:
            continue
        target = m.group(2) or "python"
        if target != name and (target not in layer or layer[target] >= layer[name]):
            problems.append(f"{os.path.relpath(file, root)}:{n}: {name} (layer {layer[name]}) "
                            f"includes {target} (layer {layer.get(target, '?')})")
# opt/ and search/ know nothing of a run: of spec/ they read only their own
# settings (plain structs the spec composes), never RunSpec or its judge.
own_settings = {"opt": {"cost_settings.h"}, "search": {"search_settings.h"}}
spec_include = re.compile(r'^\s*#\s*include\s+"engine/spec/([a-z_]+\.h)"')
for name, allowed in sorted(own_settings.items()):
    for file, n, text in source_lines(folders[name]):
        m = spec_include.match(text)
        if m and m.group(1) not in allowed:
            problems.append(f"{os.path.relpath(file, root)}:{n}: {name}/ includes spec/{m.group(1)}; "
                            f"of spec/ it reads only {', '.join(sorted(allowed))}")
# The schema's owner: SQL text, prepared statements and Select() stay in engine/store/.
sql = re.compile(r'"\s*(SELECT|INSERT|UPDATE|DELETE|CREATE|DROP|ALTER|PRAGMA|WITH)\s|\bStatement\b|\bSelect\(')
for name, path in sorted(folders.items()):
    if name == "store":
        continue
    for file, n, text in source_lines(path):
        if sql.search(text) and not text.lstrip().startswith("//"):
            problems.append(f"{os.path.relpath(file, root)}:{n}: SQL outside engine/store/: {text.strip()[:80]}")
# Statuses are types (engine/result/status.h): a run's status text is
# written and read only by result/ and store/; elsewhere a status is a
# RunStatus, so no literal names one (display words such as "feasible" are
# not statuses; "failed" and "infeasible" are checked where compared).
status = re.compile(r'"(ok|pending|running)"|[=!]=\s*"(failed|infeasible)"|"(failed|infeasible)"\s*[=!]=')
# A start's origin is a StartOrigin (engine/result/start_origin.h) the same
# way: its text is compared or assigned only in result/ and store/.
origin = re.compile(r'\.(best_)?origin\s*(==|!=|=)\s*"|"(global|local|polish|stored|cross-seed)"\s*[=!]=')
for name, path in sorted(folders.items()):
    if name in ("store", "result"):
        continue
    for file, n, text in source_lines(path):
        code = text.split("//")[0]
        for what, literal in (("a status", status), ("an origin", origin)):
            if literal.search(code):
                problems.append(f"{os.path.relpath(file, root)}:{n}: {what} literal outside "
                                f"engine/result/ and engine/store/: {text.strip()[:80]}")
for p in problems:
    print("layering_test:", p)
if problems:
    sys.exit(1)
print(f"layering_test: {len(folders)} folders, every include points down, opt/ and search/ read only "
      "their settings of spec/, SQL only in engine/store/, "
      "status and origin text only in engine/result/ and engine/store/")
