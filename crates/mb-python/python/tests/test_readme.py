"""The examples of the README and of the crate docs run and assert."""

import pathlib
import re
import subprocess
import sys

import meshbench
from conftest import ROOT


def test_package_doctest():
    import doctest

    failures, tried = doctest.testmod(meshbench)
    assert tried > 0 and failures == 0


def test_crate_doc_example():
    lib = (ROOT / "crates" / "mb-python" / "src" / "lib.rs").read_text()
    block = re.search(r"//! ```python\n(.*?)//! ```", lib, re.S).group(1)
    code = "\n".join(line[4:] for line in block.splitlines())
    exec(compile(code, "lib.rs example", "exec"), {})


def test_readme_one_liner():
    readme = (ROOT / "README.md").read_text()
    line = next(l for l in readme.splitlines() if l.strip().startswith('python -c "import meshbench'))
    code = line.strip()[len('python -c "') : -1]
    subprocess.run([sys.executable, "-c", code], check=True)
