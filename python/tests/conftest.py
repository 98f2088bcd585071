"""Shared fixtures: the CLI binary (for byte-for-byte comparisons) and a scratch directory."""
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def stwo_binary():
    path = os.path.abspath(os.environ.get("STWO_BINARY", str(ROOT / "build" / "stwo")))
    if not os.access(path, os.X_OK):
        pytest.fail(f"no stwo binary at {path} (set STWO_BINARY or build first)")
    return path


@pytest.fixture
def cli(stwo_binary, tmp_path):
    """Runs `stwo ARGS...` in tmp_path; returns the CompletedProcess."""

    def run(*args):
        return subprocess.run([stwo_binary, *map(str, args)], cwd=tmp_path, capture_output=True, text=True)

    return run
