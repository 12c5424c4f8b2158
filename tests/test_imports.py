"""The package's import graph, function-level imports included: no cycle, and nothing imported
against the order of the stages (a stage's package may import the base modules and the packages of
earlier stages only; the base modules no stage package)."""

import ast

from conftest import REPO

SRC = REPO / "src"
#: The stages' packages in pipeline order.
STAGES = ("corpus", "align", "masks", "stabilize", "mmm", "trajectory", "render", "lipsync", "turing", "report", "sweeps")
#: Packages that drive the stages from outside (the command line, ``say``, the workflow's helpers).
DRIVERS = ("cli", "say", "workflow_tools")
#: The imports against the order that remain: the masks stage registers frames with the
#: stabilization stage's homography and warp before that stage runs (a move for another change).
KNOWN = {("speechmorph.masks.auto", "speechmorph.stabilize.homography"),
         ("speechmorph.masks.auto", "speechmorph.stabilize.warp")}


def modules() -> dict[str, object]:
    out = {}
    for path in (SRC / "speechmorph").rglob("*.py"):
        parts = list(path.relative_to(SRC).with_suffix("").parts)
        out[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return out


def imports(name: str, path, known: dict) -> set[str]:
    """The package modules ``name`` imports anywhere in its file (a from-import of a package's
    names counts as an import of the package, of a module as the module)."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                parts = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
                parts = parts[: len(parts) - (node.level - 1)]
                base = ".".join(parts + ([node.module] if node.module else []))
            else:
                base = node.module or ""
            subs = {f"{base}.{a.name}" for a in node.names} & set(known)
            out |= subs or {base}
    return {m for m in out if m in known and m != name}


def graph() -> dict[str, set[str]]:
    known = modules()
    return {name: imports(name, path, known) for name, path in known.items()}


def _package(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else None


def test_there_is_no_import_cycle():
    edges = graph()
    index, low, stack, on, cycles = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(edges[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                cycles.append(sorted(component))

    for v in sorted(edges):
        if v not in index:
            visit(v)
    assert cycles == []


def test_nothing_is_imported_against_the_stage_order():
    against = set()
    for module, deps in graph().items():
        mine = _package(module)
        if mine in DRIVERS:
            continue
        for dep in deps:
            theirs = _package(dep)
            if theirs not in STAGES or theirs == mine:
                continue
            if mine not in STAGES or STAGES.index(theirs) > STAGES.index(mine):
                against.add((module, dep))
    assert against == KNOWN


def test_the_graph_sees_function_level_imports():
    """A function-level import is an edge (render's lip opening, imported inside a function of
    the Turing analysis), so the two tests above would see one against the order."""
    assert "speechmorph.render.renderer" in graph()["speechmorph.turing.analysis"]
