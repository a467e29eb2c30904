"""Import contracts: no import cycles, and jobs that only read results never load Drake or scipy's solvers.

The static check is import-linter's (contracts in pyproject.toml); the run-time check imports what each light
job imports in a fresh interpreter and lists the heavy modules it pulled in (the kinds are found at run time,
which no static check sees).
"""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
# scipy's own package is light (pint imports it); its solvers and transforms are not
HEAVY = (
    "pydrake",
    "scipy.optimize",
    "scipy.integrate",
    "scipy.fft",
    "scipy.stats",
    "vdstudy.model",
    "vdstudy.simulate",
)


def test_import_contracts_hold():
    linter = Path(sys.executable).with_name("lint-imports")
    result = subprocess.run([str(linter)], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-2000:]
    assert "0 broken" in result.stdout


def heavy_modules(code: str) -> list[str]:
    """The heavy modules a fresh interpreter has loaded after running `code`."""
    return heavy_modules_among(code, HEAVY)


def heavy_modules_among(code: str, heavy: tuple[str, ...]) -> list[str]:
    """The modules starting with one of `heavy` that a fresh interpreter has loaded after running `code`."""
    probe = f"{code}\nimport sys\nprint(sorted({{m for m in sys.modules if m.startswith({heavy!r})}}))"
    result = subprocess.run([sys.executable, "-c", probe], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    return eval(result.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def warm_design_cache():
    """A sampled study's design is computed once (SALib, scipy.stats), then read from the design cache."""
    warm = "import glob\nfrom vdstudy.plan import make_plan\nfor f in sorted(glob.glob('studies/*.yaml')): make_plan(f)"
    subprocess.run([sys.executable, "-c", warm], cwd=ROOT, check=True, capture_output=True, timeout=300)


@pytest.mark.parametrize(
    "code",
    [
        "import vdstudy.report.index",
        "import vdstudy.report.render",
        "import vdstudy.cli",
        # every kind's light part, and the plan of a study of each kind (what the Snakefile does at parse time)
        "from vdstudy.registry import registry, study_model; registry(); study_model()",
        "import glob\nfrom vdstudy.plan import make_plan\nfor f in sorted(glob.glob('studies/*.yaml')): make_plan(f)",
    ],
)
def test_light_jobs_load_no_drake_and_no_solvers(code, warm_design_cache):
    heavy = heavy_modules(code)
    assert heavy == [], heavy[:10]


def test_a_sampled_design_is_computed_once_and_read_from_the_cache(tmp_path, monkeypatch):
    from vdstudy.factors import cached_design

    monkeypatch.setenv("VDSTUDY_CACHE", str(tmp_path))
    calls = []
    what = {"kind": "test", "seed": 1}
    first = cached_design(what, lambda: calls.append(1) or np.arange(6.0).reshape(3, 2))
    again = cached_design(what, lambda: calls.append(1) or np.zeros((3, 2)))
    assert calls == [1] and (again == first).all() and len(list(tmp_path.glob("designs/*.npy"))) == 1


def test_the_index_job_loads_neither_units_nor_arrays_nor_the_kinds():
    # it reads summary.json and the case records only
    loaded = heavy_modules_among(
        "import vdstudy.cli, vdstudy.report.index", ("pint", "numpy", "pandas", "vdstudy.registry")
    )
    assert loaded == [], loaded
