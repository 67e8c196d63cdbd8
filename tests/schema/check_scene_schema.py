#!/usr/bin/python3
"""Validates scene files against docs/scene.schema.json (Debian's python3-jsonschema).

usage: check_scene_schema.py SOURCE_DIR

Every file of assets/scenes and the example of docs/scene-format.md must validate; the negative
controls from tests/data/bad_scenes, each broken in a way the schema states, must not: a schema
that accepted everything would pass the first half and fail here.
"""
import json
import pathlib
import re
import sys

import jsonschema

# Broken in a way the schema can see (the rest of bad_scenes breaks rules only the loader knows:
# cycles, missing groups, NaN literals, ...).
SCHEMA_LEVEL_BAD = [
    "unknown-key.json", "wrong-type.json", "zero-segments.json", "negative-segments.json",
    "colour-out-of-range.json", "future-version.json", "unknown-transform.json", "short-matrix.json",
    "no-nodes.json", "not-an-object.json", "zero-fov.json", "negative-diffuse.json", "unknown-mesh.json",
    "too-many-lights.json", "light-key-of-other-type.json", "spot-cutoff-out-of-range.json", "negative-shininess.json",
]


def main() -> int:
    src = pathlib.Path(sys.argv[1])
    schema = json.loads((src / "docs/scene.schema.json").read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    failures = 0

    docs = (src / "docs/scene-format.md").read_text()
    examples = re.findall(r"```json\n(.*?)```", docs, flags=re.S)
    good = [(p.name, json.loads(p.read_text())) for p in sorted((src / "assets/scenes").glob("*.json"))]
    good += [(f"docs/scene-format.md example {i}", json.loads(e)) for i, e in enumerate(examples)]
    if len(good) < 4 or not examples:
        print(f"expected the asset scenes and the docs example, found {len(good)} documents")
        return 1
    for name, doc in good:
        errors = sorted(validator.iter_errors(doc), key=lambda e: list(e.path))
        for e in errors:
            print(f"{name}: {'/'.join(map(str, e.path)) or 'top level'}: {e.message[:200]}")
        print(f"{name}: {'ok' if not errors else 'INVALID'}")
        failures += bool(errors)

    for name in SCHEMA_LEVEL_BAD:
        doc = json.loads((src / "tests/data/bad_scenes" / name).read_text())
        if validator.is_valid(doc):
            print(f"{name}: accepted, but the schema must refuse it")
            failures += 1
        else:
            print(f"{name}: refused, as it must be")
    print(f"{failures} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
