"""Shared fixtures of the Python binding tests: the CLI (the oracle the bindings must agree with) and the
bundled examples. ctest sets POISE_CLI, POISE_SOURCE_DIR and PYTHONPATH=build/python."""
import glob
import json
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("POISE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("POISE_CLI", os.path.join(SOURCE_DIR, "build", "tools", "poise", "poise"))
BIPED12 = os.path.join(SOURCE_DIR, "..", "shared", "models", "biped12", "Biped_12DOF_210923.urdf")
if not os.path.exists(BIPED12):
    BIPED12 = "/work/shared/models/biped12/Biped_12DOF_210923.urdf"


def example_scenes():
    files = sorted(glob.glob(os.path.join(SOURCE_DIR, "examples", "*.json")) +
                   glob.glob(os.path.join(SOURCE_DIR, "examples", "theory", "*.json")))
    return [f for f in files if '"poise-scene/1"' in open(f).read()]


def run_cli(*args):
    """Runs the CLI; returns (exit status, parsed JSON stdout or None, stderr)."""
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=120)
    out = json.loads(p.stdout) if p.stdout.strip().startswith(("{", "[")) else None
    return p.returncode, out, p.stderr


@pytest.fixture(scope="session")
def cli():
    if not os.path.exists(CLI):
        pytest.fail(f"poise CLI not found at {CLI} (set POISE_CLI)")
    return run_cli
