"""Shared by the Python tests: where the command line and the bundled models are.

The tests compare the bindings with the `pixsrp` command line of the same source tree: PIXSRP_CLI names it (ctest
sets it), else build/apps/pixsrp."""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli():
    path = Path(os.environ.get("PIXSRP_CLI", ROOT / "build" / "apps" / "pixsrp"))
    if not path.exists():
        pytest.fail(f"the pixsrp command line is not at {path}: build it (scripts/setup.sh) or set PIXSRP_CLI")

    def run(*args, json_out=False):
        done = subprocess.run([str(path), *map(str, args)], capture_output=True, text=True)
        if done.returncode != 0:
            raise AssertionError(f"pixsrp {' '.join(map(str, args))} failed ({done.returncode}): {done.stderr}")
        return json.loads(done.stdout) if json_out else done.stdout

    return run


@pytest.fixture(scope="session")
def models():
    return ROOT / "models"


@pytest.fixture(scope="session")
def boxwing(models):
    import pixsrp

    return pixsrp.Model(models / "gnss_boxwing.yaml")


def rows(path):
    """A table's lines without the metadata that differs between any two runs (time, command line)."""
    keep = []
    for line in Path(path).read_text().splitlines():
        if line.startswith(("# utc_time:", "# command_line:", "Current time")) or '"utc_time"' in line or '"command_line"' in line:
            continue
        keep.append(line)
    return keep
