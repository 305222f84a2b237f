#!/usr/bin/env python3
"""The include graph says the layers (docs/architecture.md): a file of a layer
includes only its own layer and the layers below it. Each layer is a folder
under include/adrc/ and src/. Exits 1 listing every include that points up.

    core < design < sim < scenario, ident < codegen, studies < report < (apps, python, web)

codegen and studies stand side by side: neither includes the other; so do
scenario and ident (identification from measured data)."""
import pathlib
import re
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2])
# What each layer may include (besides itself).
BELOW = {
    "core": set(),
    "design": {"core"},
    "sim": {"core", "design"},
    "scenario": {"core", "design", "sim"},
    "ident": {"core", "design", "sim"},
    "codegen": {"core", "design", "sim", "scenario"},
    "studies": {"core", "design", "sim", "scenario", "ident"},
    "report": {"core", "design", "sim", "scenario", "studies", "ident"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"adrc/(\w+)/', re.M)

problems = []
files = 0
for layer in BELOW:
    for top in (ROOT / "include" / "adrc" / layer, ROOT / "src" / layer):
        for f in sorted(top.rglob("*")):
            if f.suffix not in {".hpp", ".cpp", ".h", ".in"}:
                continue
            files += 1
            for m in INCLUDE.finditer(f.read_text()):
                to = m.group(1)
                if to != layer and to not in BELOW[layer]:
                    line = f.read_text()[: m.start()].count("\n") + 1
                    problems.append(f"{f.relative_to(ROOT)}:{line}: {layer} includes adrc/{to}/ (allowed: "
                                    f"{', '.join(sorted(BELOW[layer])) or 'nothing else'})")
if files < 100:
    sys.exit(f"check_layers: only {files} files found under {ROOT}: wrong root?")
for p in problems:
    print(p)
print(f"check_layers: {files} files, {len(problems)} includes that point up")
sys.exit(1 if problems else 0)
