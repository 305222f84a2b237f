#!/usr/bin/python3
"""EmbeddedArduino.Zip: the Arduino library zip (target arduino_zip) is laid out
as the Library Manager and the IDE's "Add .ZIP Library" expect, then unpacks it
for the sketch tests (EmbeddedArduino.iwp, .case_study compile from the copy).

usage: check_arduino_zip.py ZIP PROJECT_VERSION SOURCE_DIR UNPACK_DIR

Checks, each failure naming the file or field:
- one folder adrc/ at the zip's root, whose name is library.properties' name;
- adrc/library.properties with every property the Arduino IDE 1.8 requires
  (name, version, author, maintainer, sentence, paragraph, url; it refuses the
  library without one), a category of the specification's list, version =
  PROJECT_VERSION and MAJOR.MINOR.PATCH, and each `includes` header in src/;
- adrc/keywords.txt, adrc/library.json (name and version as library.properties'),
  adrc/src/ (the recursive layout: no utility/ folder beside it);
- every example of arduino/adrc/examples as examples/<name>/<name>.ino, with
  each header it #includes "..." in its folder (the generated gains);
- src/adrc/core/ holds exactly include/adrc/core/*.hpp, byte for byte.
"""
import json
import pathlib
import re
import shutil
import sys
import zipfile

# The specification's categories (arduino-cli library-specification, rev. 2.2).
CATEGORIES = {"Display", "Communication", "Signal Input/Output", "Sensors", "Device Control", "Timing",
              "Data Storage", "Data Processing", "Other"}
IDE_REQUIRED = ["name", "version", "author", "maintainer", "sentence", "paragraph", "url"]

problems = []


def fail(msg):
    problems.append(msg)


def properties(text):
    out = {}
    for n, line in enumerate(text.splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        if "=" not in line:
            fail(f"library.properties line {n}: not key=value: {line!r}")
            continue
        k, v = line.split("=", 1)
        out[k.strip()] = v.strip()
    return out


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    zpath, version, source, unpack = pathlib.Path(sys.argv[1]), sys.argv[2], pathlib.Path(sys.argv[3]), \
        pathlib.Path(sys.argv[4])
    if not zpath.is_file():
        sys.exit(f"{zpath}: no such zip (build the target arduino_zip)")
    with zipfile.ZipFile(zpath) as z:
        names = z.namelist()
        bad = z.testzip()
        if bad:
            fail(f"{zpath.name}: {bad} is corrupt")
        tops = {n.split("/", 1)[0] for n in names}
        if tops != {"adrc"}:
            sys.exit(f"{zpath.name}: the root holds {sorted(tops)}, not the one folder adrc/")
        files = {n[len("adrc/"):]: z.read(n) for n in names if not n.endswith("/")}

    for need in ["library.properties", "keywords.txt", "library.json", "src/adrc.h"]:
        if need not in files:
            fail(f"{zpath.name}: no adrc/{need}")
    if any(f.startswith("utility/") for f in files):
        fail(f"{zpath.name}: a utility/ folder beside src/ (the recursive layout has none)")

    props = properties(files.get("library.properties", b"").decode("utf-8"))
    for k in IDE_REQUIRED:
        if k not in props:
            fail(f"library.properties: no {k}= (the Arduino IDE 1.8 refuses a library without it)")
    if props.get("name") and props["name"] != "adrc":
        fail(f"library.properties: name={props['name']}, but the zip's folder is adrc/")
    if props.get("version") != version:
        fail(f"library.properties: version={props.get('version')}, not the project's {version}")
    if not re.fullmatch(r"[0-9]+\.[0-9]+\.[0-9]+", props.get("version", "")):
        fail(f"library.properties: version={props.get('version')} is not MAJOR.MINOR.PATCH")
    if props.get("category") not in CATEGORIES:
        fail(f"library.properties: category={props.get('category')} is not one of {sorted(CATEGORIES)}")
    for inc in filter(None, (s.strip() for s in props.get("includes", "").split(","))):
        if f"src/{inc}" not in files:
            fail(f"library.properties: includes={inc}, but there is no src/{inc}")
    if "url" in props and not props["url"]:
        print("note: library.properties url= is empty (set project(... HOMEPAGE_URL ...) to fill it)")

    try:
        manifest = json.loads(files.get("library.json", b"{}"))
    except json.JSONDecodeError as e:
        fail(f"library.json: not JSON: {e}")
        manifest = {}
    for k in ["name", "version"]:
        if manifest.get(k) != props.get(k):
            fail(f"library.json: {k} {manifest.get(k)!r} is not library.properties' {props.get(k)!r}")

    examples = sorted(p.name for p in (source / "arduino/adrc/examples").iterdir() if p.is_dir())
    if not examples:
        fail(f"{source}/arduino/adrc/examples: no examples")
    for ex in examples:
        ino = f"examples/{ex}/{ex}.ino"
        if ino not in files:
            fail(f"{zpath.name}: no adrc/{ino}")
            continue
        for hdr in re.findall(r'^\s*#\s*include\s+"([^"]+)"', files[ino].decode("utf-8"), re.MULTILINE):
            if f"examples/{ex}/{hdr}" not in files:
                fail(f"{zpath.name}: {ino} includes \"{hdr}\", but there is no adrc/examples/{ex}/{hdr}")

    core = {p.name: p.read_bytes() for p in (source / "include/adrc/core").glob("*.hpp")}
    shipped = {f[len("src/adrc/core/"):]: b for f, b in files.items() if f.startswith("src/adrc/core/")}
    for name in sorted(set(core) | set(shipped)):
        if name not in shipped:
            fail(f"{zpath.name}: no adrc/src/adrc/core/{name} (include/adrc/core has it)")
        elif name not in core:
            fail(f"{zpath.name}: adrc/src/adrc/core/{name} is not in include/adrc/core")
        elif core[name] != shipped[name]:
            fail(f"{zpath.name}: adrc/src/adrc/core/{name} differs from include/adrc/core/{name}")

    if problems:
        print("\n".join(f"FAIL: {p}" for p in problems))
        sys.exit(1)
    shutil.rmtree(unpack, ignore_errors=True)
    with zipfile.ZipFile(zpath) as z:
        z.extractall(unpack)
    print(f"{zpath.name}: {len(files)} files in adrc/, version {version}, examples {', '.join(examples)}, "
          f"{len(core)} core headers; unpacked in {unpack}")


if __name__ == "__main__":
    main()
