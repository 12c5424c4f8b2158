"""Per-rule code digests: a rule reruns when, and only when, package code it runs changes."""

from speechmorph.workflow_tools.code_digest import digest, package_files

from conftest import REPO


def _tree(tmp_path):
    pkg = tmp_path / "src" / "speechmorph"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "sub" / "__init__.py").write_text("")
    (pkg / "sub" / "a.py").write_text("from . import b\nimport numpy\n")
    (pkg / "sub" / "b.py").write_text("from ..c import thing\n")
    (pkg / "c.py").write_text("thing = 1\n")
    (pkg / "unused.py").write_text("x = 2\n")
    script = tmp_path / "script.py"
    script.write_text("from speechmorph.sub.a import something\n")
    return tmp_path / "src", script


def test_follows_imports_transitively(tmp_path):
    src, script = _tree(tmp_path)
    names = sorted(str(p.relative_to(src)) for p in package_files(script, src))
    assert names == ["speechmorph/__init__.py", "speechmorph/c.py", "speechmorph/sub/__init__.py",
                     "speechmorph/sub/a.py", "speechmorph/sub/b.py"]


def test_digest_changes_only_with_code_the_script_runs(tmp_path):
    src, script = _tree(tmp_path)
    before = digest(script, src)
    (src / "speechmorph" / "unused.py").write_text("x = 3\n")
    assert digest(script, src) == before
    (src / "speechmorph" / "c.py").write_text("thing = 2\n")
    assert digest(script, src) != before


def test_real_rule_scripts():
    files = {p.name for p in package_files(REPO / "workflow" / "scripts" / "summarize_alignment.py", REPO / "src")}
    assert {"summary.py", "aligner.py", "alignment_errors.py"} <= files and "homography.py" not in files
