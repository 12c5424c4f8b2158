"""Which package code a rule runs, and a digest of it.

A rule's script imports modules of :mod:`speechmorph`; those import others. The
digest covers exactly the package files reached that way, so a rule's jobs rerun
(through Snakemake's params trigger) when, and only when, code they run changes.
"""

from __future__ import annotations

import ast
import functools
import hashlib
from pathlib import Path

PACKAGE = "speechmorph"


def _module_file(src_root: Path, dotted: str) -> Path | None:
    base = src_root.joinpath(*dotted.split("."))
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def _dotted(src_root: Path, path: Path) -> str:
    rel = path.relative_to(src_root).with_suffix("")
    parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
    return ".".join(parts)


def _import_statements(text: str) -> str:
    """The top-level import statements of a Snakemake file (the rest is not Python)."""
    out, depth = [], 0
    for line in text.splitlines():
        if depth or line.startswith(("import ", "from ")):
            out.append(line)
            depth += line.count("(") - line.count(")")
    return "\n".join(out)


def _imports(path: Path, src_root: Path) -> frozenset[str]:
    """Dotted names of the package modules (and candidate submodules) that ``path`` imports
    (a Python file, or a Snakemake file's import statements)."""
    stat = path.stat()
    return _parsed_imports(path, src_root, stat.st_mtime_ns, stat.st_size)


@functools.lru_cache(maxsize=None)
def _parsed_imports(path: Path, src_root: Path, mtime_ns: int, size: int) -> frozenset[str]:
    """:func:`_imports`, parsed once per file version (the workflow digests ~40 scripts whose
    closures share most files)."""
    text = path.read_text()
    tree = ast.parse(text if path.suffix == ".py" else _import_statements(text), filename=str(path))
    here = _dotted(src_root, path) if path.is_relative_to(src_root) else ""
    is_package = path.name == "__init__.py"
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names if a.name.split(".")[0] == PACKAGE}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                parts = here.split(".")
                parent = parts if is_package else parts[:-1]
                parent = parent[: len(parent) - (node.level - 1)]
                base = ".".join(parent + ([node.module] if node.module else []))
            else:
                base = node.module or ""
            if base.split(".")[0] != PACKAGE:
                continue
            names.add(base)
            names |= {f"{base}.{a.name}" for a in node.names}
    return frozenset(names)


def package_files(script: str | Path, src_root: str | Path) -> list[Path]:
    """Package files a script (or a Snakemake file) runs: its speechmorph imports, followed
    transitively, parents included."""
    src_root = Path(src_root)
    todo, seen = [Path(script)], set()
    files: set[Path] = set()
    while todo:
        path = todo.pop()
        for dotted in _imports(path, src_root):
            parts = dotted.split(".")
            for i in range(1, len(parts) + 1):           # importing a.b.c runs a/__init__, a/b/__init__ too
                f = _module_file(src_root, ".".join(parts[:i]))
                if f is not None and f not in seen:
                    seen.add(f)
                    files.add(f)
                    todo.append(f)
    return sorted(files)


def digest(script: str | Path, src_root: str | Path) -> str:
    """SHA-256 (16 hex digits) of the package files ``script`` runs, with their paths."""
    h = hashlib.sha256()
    for f in package_files(script, src_root):
        h.update(f"{f.relative_to(src_root)}\0".encode())
        h.update(f.read_bytes())
    return h.hexdigest()[:16]
