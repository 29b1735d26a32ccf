"""The `wheelrail` command line the tests compare against: $WHEELRAIL_BIN, or the binary of the
workspace's cargo build (target/debug or target/release, under $CARGO_TARGET_DIR if set)."""

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]


def _find_cli():
    if os.environ.get("WHEELRAIL_BIN"):
        return os.environ["WHEELRAIL_BIN"]
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    for profile in ("debug", "release"):
        p = target / profile / "wheelrail"
        if p.exists():
            return str(p)
    return shutil.which("wheelrail")


@pytest.fixture(scope="session")
def cli():
    path = _find_cli()
    if path is None:
        pytest.fail("no wheelrail binary: build it (cargo build -p wheelrail-cli) or set WHEELRAIL_BIN")

    def run(*args, check=True):
        env = {k: v for k, v in os.environ.items() if not k.startswith("SLURM_")}
        p = subprocess.run([path, *args], capture_output=True, text=True, env=env)
        if check and p.returncode != 0:
            raise AssertionError(f"wheelrail {' '.join(args)}: exit {p.returncode}: {p.stderr}")
        return p

    def json_of(*args):
        return json.loads(run(*args, "--json").stdout)

    run.json = json_of
    return run
