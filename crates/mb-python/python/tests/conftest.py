"""Shared fixtures: the 3DTK sample, the command-line binary, a seeded synthetic cloud."""

import os
import pathlib
import subprocess

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[4]
"""The workspace root (crates/mb-python/python/tests -> root)."""

SAMPLE = ROOT.parent / "shared" / "data" / "3dtk-sample"


@pytest.fixture(scope="session")
def sample():
    """The 3DTK sample folder, or a skip with a notice when it is absent."""
    if not SAMPLE.is_dir():
        pytest.skip(f"the 3DTK sample {SAMPLE} is absent: skipping the real-data comparison")
    return SAMPLE


@pytest.fixture(scope="session")
def cli():
    """The meshbench binary: $MESHBENCH_CLI, else target/release/meshbench (built here if
    missing, with mb-python so that both share one set of compiled dependencies)."""
    given = os.environ.get("MESHBENCH_CLI")
    if given:
        return pathlib.Path(given)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    binary = target / "release" / "meshbench"
    if not binary.exists():
        subprocess.run(
            ["cargo", "build", "--release", "--locked", "-p", "meshbench", "-p", "mb-python"], cwd=ROOT, check=True
        )
    return binary


def tilted_plane(n=20_000, seed=1):
    """A seeded tilted plane of n points, N x 3 float64."""
    xy = np.random.default_rng(seed).uniform(0, 2, size=(n, 2))
    return np.column_stack([xy, 0.1 * xy[:, 0]])
