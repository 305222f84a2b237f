#!/usr/bin/env python3
"""No hand-written source file is over 600 lines (docs/architecture.md): C++,
Python and JavaScript under the project's source folders, the build trees and
installed node modules left out. Exits 1 listing the files over."""
import pathlib
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2])
LIMIT = 600
FOLDERS = ["apps", "bench", "fuzz", "include", "python", "scripts", "src", "tests", "tools", "web", "examples", "arduino"]
SUFFIXES = {".cpp", ".hpp", ".h", ".c", ".ino", ".py", ".js", ".mjs", ".sh"}

over, files = [], 0
for folder in FOLDERS:
    for f in sorted((ROOT / folder).rglob("*")):
        if f.suffix not in SUFFIXES or "node_modules" in f.parts or not f.is_file():
            continue
        files += 1
        n = sum(1 for _ in f.open(errors="replace"))
        if n > LIMIT:
            over.append(f"{f.relative_to(ROOT)}: {n} lines, more than {LIMIT}")
if files < 100:
    sys.exit(f"check_sizes: only {files} files found under {ROOT}: wrong root?")
for o in over:
    print(o)
print(f"check_sizes: {files} files, {len(over)} over {LIMIT} lines")
sys.exit(1 if over else 0)
