"""The bad-input table of docs/corpora.md says what the tests assert: every message in it appears in a test."""

from __future__ import annotations

import ast
import re

from conftest import REPO

PLACEHOLDER = re.compile(r"<[^>]*>|\.\.\.")
CODE = re.compile(r"``(.+?)``|`([^`]+)`")


def bad_input_messages(page: str) -> list[str]:
    """The messages (code spans of the table's second column) under "## Bad input"."""
    section = page.split("\n## Bad input", 1)[1].split("\n## ", 1)[0]
    rows = [line for line in section.splitlines() if line.startswith("| ") and not line.startswith("| input")]
    cells = [re.split(r"(?<!`)\|(?!`)", row)[2] for row in rows]
    return [a or b for cell in cells for a, b in CODE.findall(cell)]


def fragments(message: str) -> list[str]:
    """The literal parts of a message, between its placeholders, long enough to mean something."""
    parts = (p.strip(" :;,()/").strip() for p in PLACEHOLDER.split(message.strip()))
    return [p for p in parts if len(p) >= 10 or p.isdigit()]


def strings_of_the_tests() -> str:
    """Every string constant of the other test modules (implicitly joined ones whole; regex escapes
    of ``pytest.raises(match=...)`` undone), one per line."""
    out = []
    for path in sorted((REPO / "tests").glob("test_*.py")):
        if path.name != "test_readme.py":
            out += [node.value for node in ast.walk(ast.parse(path.read_text()))
                    if isinstance(node, ast.Constant) and isinstance(node.value, str)]
    return re.sub(r"\\(.)", r"\1", "\n".join(out))


def test_every_bad_input_message_in_the_docs_is_asserted_by_a_test():
    tests = strings_of_the_tests()
    messages = bad_input_messages((REPO / "docs" / "corpora.md").read_text())
    assert len(messages) >= 30, messages
    missing = {m: [f for f in fragments(m) if f not in tests] for m in messages}
    assert {m: f for m, f in missing.items() if f} == {}


def test_the_check_reads_placeholders_and_code_spans():
    assert fragments("<clip>: frame rate 30 fps differs (corpus.fps)") == ["frame rate 30 fps differs (corpus.fps"]
    table = "\n## Bad input\n\n| input | message | when |\n|---|---|---|\n| x | `413` / ``a `b` c`` | now |\n"
    assert bad_input_messages(table) == ["413", "a `b` c"]
