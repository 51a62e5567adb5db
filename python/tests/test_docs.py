"""Every ```python block of docs/python.md runs, in order, in one namespace,
from the source folder (its paths are relative to it)."""
import os
import re

from conftest import SOURCE


def test_python_md_examples_run(monkeypatch):
    text = open(os.path.join(SOURCE, "docs", "python.md")).read()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) >= 6
    monkeypatch.chdir(SOURCE)
    namespace = {}
    for i, block in enumerate(blocks):
        exec(compile(block, "docs/python.md block %d" % (i + 1), "exec"), namespace)
