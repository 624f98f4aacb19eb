import os
import subprocess
import sys

import pytest

# Shared independent checks (tests/python/fcg_checks.py).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))


@pytest.fixture(scope="session")
def tool():
    path = os.environ.get("FCG_TOOL")
    # Run through CTest, which sets FCG_TOOL; without it the test must fail, not skip.
    assert path and os.path.exists(path), "FCG_TOOL must name the fcg-tool binary (run through ctest)"
    return path


def run(tool, *args, timeout=120):
    return subprocess.run([tool, *args], capture_output=True, text=True, timeout=timeout)
