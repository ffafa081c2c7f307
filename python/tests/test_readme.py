"""The README's Python section runs as written (from the repository's root, as its paths
assume), and its commands name what exists."""
import os
import re

from conftest import SOURCE_DIR


def python_section():
    text = (SOURCE_DIR / "README.md").read_text(encoding="utf-8")
    m = re.search(r"^## Python\n(.*?)^## ", text, re.S | re.M)
    assert m, "the README has no '## Python' section"
    return m.group(1)


def test_readme_python_blocks_run(monkeypatch):
    blocks = re.findall(r"```python\n(.*?)```", python_section(), re.S)
    assert blocks
    monkeypatch.chdir(SOURCE_DIR)
    for code in blocks:
        exec(compile(code, "README.md", "exec"), {"__name__": "readme"})


def test_readme_names_the_examples():
    section = python_section()
    assert "examples/python" in section
    examples = sorted(p.name for p in (SOURCE_DIR / "examples" / "python").glob("[0-9][0-9]_*.py"))
    assert len(examples) >= 3
    assert os.path.exists(SOURCE_DIR / "scripts" / "test.sh")
