"""``config/README.md``: every setting of ``params.yaml``, generated from the params schema
(``src/speechmorph/params.schema.yaml``), so that the page and the validation cannot disagree.

    python -m speechmorph.workflow_tools.config_docs --write config/README.md
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import yaml

from ..atomic import write_text

SCHEMA = Path(__file__).resolve().parents[1] / "params.schema.yaml"
INTRO = """# Configuration

The workflow reads `params.yaml` (the built-in synthetic corpus) and, on top of it, any
`--configfile` (`configs/grid_s1.yaml`: GRID speaker 1; `configs/ci.yaml`: the test corpus) and
`--config key=value` given on the command line. Every key is checked against
`src/speechmorph/params.schema.yaml` before any job runs: an unknown key, a wrong type or a value
out of range stops the run with the key's name. A corpus of your own: copy `configs/grid_s1.yaml`,
set `corpus.name`, `corpus.kind` and `corpus.path`.

This page is generated from the schema (`make config-docs`; a test fails when it is stale).
"""


def _type(node: dict) -> str:
    if "enum" in node:
        return " \\| ".join(f"`{v}`" for v in node["enum"])
    kind = node.get("type", "")
    return " or ".join(kind) if isinstance(kind, list) else str(kind)


def _default(node: dict) -> str:
    if "default" not in node or node.get("type") == "object":
        return ""
    return f"`{json.dumps(node['default'])}`"


def _text(node: dict) -> str:
    return " ".join(str(node.get("description", "")).split()).replace("|", "\\|")


def rows(node: dict, prefix: str = "") -> list[tuple[str, str, str, str]]:
    """(key, type, default, description) of every setting under ``node``, depth first, in the
    schema's order; an object's own row comes before its keys'."""
    out = []
    for name, child in node.get("properties", {}).items():
        key = f"{prefix}{name}"
        out.append((key, _type(child), _default(child), _text(child)))
        out += rows(child, key + ".")
    return out


def render(schema_path: Path = SCHEMA) -> str:
    schema = yaml.safe_load(schema_path.read_text())
    top = [name for name in schema["properties"]]
    lines = [INTRO, "Top-level blocks: " + ", ".join(f"`{n}`" for n in top) + ".", ""]
    lines += ["| key | type | default | meaning |", "|---|---|---|---|"]
    lines += [f"| `{k}` | {t} | {d} | {m} |" for k, t, d, m in rows(schema)]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--write", type=Path, help="write the page here (default: print it)")
    args = ap.parse_args(argv)
    text = render()
    if args.write:
        write_text(args.write, text)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
