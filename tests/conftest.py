"""Shared helpers: write small vehicle and study files into a temporary folder."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
# the tests' own design cache (vdstudy.factors.cached_design), inherited by the workflows they run
os.environ.setdefault("VDSTUDY_CACHE", tempfile.mkdtemp(prefix="vdstudy-cache-"))


@pytest.fixture
def write_yaml(tmp_path):
    def write(name: str, data: dict | str) -> Path:
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(data if isinstance(data, str) else yaml.safe_dump(data, sort_keys=False))
        return path

    return write


@pytest.fixture(scope="session")
def local_run(tmp_path_factory) -> Path:
    """The small sensitivity study run once with the local profile: the folder (results/, logs/, .snakemake/)."""
    from tests.workflow import LOCAL, snakemake, study_folder

    folder = study_folder(tmp_path_factory.mktemp("local_run"))
    snakemake(folder, *LOCAL)
    return folder


def one_dof(
    write_yaml, damping: str = "1 kN s/m", groups=("springs", "dampers"), channel="bounce", variants=()
) -> Path:
    """A 1-DOF oscillator without gravity (100 kg, 40 kN/m, `damping`) as a vehicle file; returns its path.

    `groups` names the parameter groups of its spring and of its damper; `channel` its deflection channel.
    """
    data = yaml.safe_load((ROOT / "tests/fixtures/one_dof.yaml").read_text())
    data["force_elements"][1]["damping"]["rate"] = damping
    data["channels"][0]["name"] = channel
    data["parameter_groups"] = [
        {"name": groups[0], "members": [{"element": "spring", "law": "stiffness"}]},
        {"name": groups[1], "members": [{"element": "damper", "law": "damping"}]},
    ]
    data["variants"] = list(variants)
    return write_yaml("one_dof.yaml", data)
