"""Every ```python block of docs/python.md runs as a user runs it: alone, as a
script file in a fresh interpreter (sys.executable, an argument vector, a
timeout), from the source folder (its paths are relative to it). A fresh
interpreter is where a first use goes wrong (the threads example deadlocked
in its first two runs, issue #23), and a script file is what Dask's worker
processes import again (the example's __main__ guard)."""
import os
import re
import subprocess
import sys

import pytest

from conftest import SOURCE

BLOCKS = re.findall(r"```python\n(.*?)```", open(os.path.join(SOURCE, "docs", "python.md")).read(), re.S)


def test_the_page_has_its_examples():
    assert len(BLOCKS) >= 8


@pytest.mark.parametrize("number", range(1, len(BLOCKS) + 1))
def test_python_md_example_runs_alone_in_a_fresh_interpreter(tmp_path, number):
    block = BLOCKS[number - 1]
    if "distributed" in block:
        pytest.importorskip("distributed")
    script = tmp_path / ("python_md_block_%d.py" % number)
    script.write_text(block)
    try:
        p = subprocess.run([sys.executable, str(script)], cwd=SOURCE, capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:  # run() has killed it
        pytest.fail("docs/python.md block %d hangs (killed after 60 s):\n%s" % (number, block))
    assert p.returncode == 0, "docs/python.md block %d:\n%s\n%s" % (number, block, p.stderr)
