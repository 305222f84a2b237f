#!/usr/bin/python3
"""EmbeddedArduino.PlatformioManifest: the Arduino zip's library.json against
PlatformIO's published library.json schema (schema/platformio-library.json;
schema/README.md says where it is from), with python3-jsonschema.

usage: check_platformio_manifest.py SCHEMA ZIP PROJECT_VERSION

The published schema declares JSON Schema 2020-12 but marks required fields in
draft-3 style, `"required": true` (or false, "false") on each property, which
2020-12 does not know (its `required` is a list on the parent): as published it
is not a valid 2020-12 schema, and would require nothing. This check reads it as
its authors mean it: each property's `"required": true` moves into its parent's
list, the others are dropped; the result must then be a valid 2020-12 schema.

What passing shows: library.json has the fields that schema requires (name,
version, description, keywords), each field has the type, length and enumerated
value the schema allows, and version is PROJECT_VERSION. A broken manifest is
checked too, and must be refused, so the check can fail. It does not show that
PlatformIO's registry accepts the library (`pio pkg publish` checks more, e.g.
the name's characters and semver) or that PlatformIO builds it: PlatformIO is
not run here. Beyond the schema, the headers and example files the manifest
names must be in the zip.
"""
import copy
import json
import sys
import zipfile

try:
    import jsonschema
except ImportError:
    sys.exit("python3-jsonschema is not installed (.ci/install-deps installs it)")


def as_intended(schema):
    """The schema with draft-3 `"required": true` on properties moved into the parents' lists."""
    s = copy.deepcopy(schema)

    def walk(node):
        if isinstance(node, dict):
            props = node.get("properties")
            if isinstance(props, dict):
                needed = [k for k, v in props.items() if isinstance(v, dict) and v.get("required") in (True, "true")]
                for v in props.values():
                    if isinstance(v, dict) and not isinstance(v.get("required"), list):
                        v.pop("required", None)
                if needed:
                    node["required"] = sorted(set(node.get("required", [])) | set(needed))
            if not isinstance(node.get("required", []), list):
                node.pop("required")
            for v in node.values():
                walk(v)
        elif isinstance(node, list):
            for v in node:
                walk(v)

    walk(s)
    return s


def errors(validator, doc):
    return sorted(f"{'/'.join(map(str, e.absolute_path)) or '(top)'}: {e.message}" for e in validator.iter_errors(doc))


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    schema_path, zpath, version = sys.argv[1:]
    with open(schema_path, encoding="utf-8") as f:
        published = json.load(f)
    V = jsonschema.validators.validator_for(published)
    try:
        V.check_schema(published)
        print(f"note: {schema_path} is a valid {V.__name__} schema as published")
    except jsonschema.SchemaError as e:
        print(f"note: as published, not a valid {V.__name__} schema ({e.message} at "
              f"{'/'.join(map(str, e.absolute_path))}): read with draft-3 'required' moved to the parents")
    schema = as_intended(published)
    V.check_schema(schema)  # raises, naming the place, if the reading is not a valid schema
    validator = V(schema)
    print(f"required at the top: {schema.get('required')}")

    with zipfile.ZipFile(zpath) as z:
        names = set(z.namelist())
        if "adrc/library.json" not in names:
            sys.exit(f"{zpath}: no adrc/library.json")
        manifest = json.loads(z.read("adrc/library.json"))

    problems = errors(validator, manifest)
    if manifest.get("version") != version:
        problems.append(f"version: {manifest.get('version')!r} is not the project's {version!r}")
    headers = manifest.get("headers", [])
    for h in [headers] if isinstance(headers, str) else headers:
        if f"adrc/src/{h}" not in names:
            problems.append(f"headers: {h} is not in the zip's adrc/src/")
    for i, ex in enumerate(manifest.get("examples", [])):
        for f in ex.get("files", []):
            if f"adrc/{ex.get('base', '')}/{f}" not in names:
                problems.append(f"examples/{i}: {ex.get('base')}/{f} is not in the zip")

    # The check must be able to fail: a manifest without a version, with too
    # long a description and an unknown repository type is refused on each.
    broken = dict(manifest, description="x" * 256, repository={"type": "cvs", "url": "u"})
    broken.pop("version", None)
    found = "\n".join(errors(validator, broken))
    for what in ["'version' is a required property", "description", "repository/type"]:
        if what not in found:
            problems.append(f"self-check: a broken manifest was not refused for {what!r} (got: {found or 'nothing'})")

    if problems:
        print("\n".join(f"FAIL: {p}" for p in problems))
        sys.exit(1)
    print(f"{zpath}: adrc/library.json {manifest['name']} {manifest['version']} passes PlatformIO's schema "
          f"({schema_path}); its headers and example files are in the zip")


if __name__ == "__main__":
    main()
