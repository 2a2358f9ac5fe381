"""Shared fixtures of the Python binding tests: the repository, the graspsim program of the same
build (GRASPSIM_EXE, set by ctest; else build/tools/graspsim) and the scenes."""

import json
import os
import pathlib
import subprocess

import pytest

import graspsim

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXE = os.environ.get("GRASPSIM_EXE", str(ROOT / "build" / "tools" / "graspsim"))

# A fast plan that the CLI's end-to-end tests use too: stopped by the iteration budget, so it
# depends only on the seed.
REFERENCE_CAN = str(ROOT / "scenes" / "reference_can.yaml")
COMPARE_FREE = str(ROOT / "scenes" / "compare_free.yaml")
COMPARE_FREE_PLAN = str(ROOT / "tests" / "physics" / "data" / "compare_free.plan.json")
BUDGET = dict(seed=1, iterations=3000, timeout=0.0)
BUDGET_ARGS = ["--seed", "1", "--iterations", "3000", "--timeout", "0"]


def cli(*args, check=True):
    """Runs the graspsim program; returns the CompletedProcess (text)."""
    if not os.path.exists(EXE):
        pytest.fail(f"the graspsim program is not built: {EXE}")
    r = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, cwd=ROOT)
    if check and r.returncode not in (0, 1):
        pytest.fail(f"graspsim {' '.join(map(str, args))} exited {r.returncode}: {r.stderr}")
    return r


def cli_json(*args):
    return json.loads(cli(*args).stdout)


@pytest.fixture(scope="session")
def can():
    return graspsim.Scene.load(REFERENCE_CAN)


@pytest.fixture(scope="session")
def free():
    return graspsim.Scene.load(COMPARE_FREE)


@pytest.fixture(scope="session")
def cli_can_plan(tmp_path_factory):
    """The CLI's plan of reference_can (seed 1, 3000 iterations, with the search), as a file."""
    path = tmp_path_factory.mktemp("cli") / "plan.json"
    r = cli("plan", REFERENCE_CAN, *BUDGET_ARGS, "--save-search", "--quiet", "--out", path)
    assert r.returncode == 0, r.stderr
    return path


def without_times(plan_json):
    """Plan JSON without what depends on the machine's speed (the stats' times)."""
    j = json.loads(plan_json) if isinstance(plan_json, str) else plan_json
    stats = j.pop("stats")

    def counts(d):
        return {k: counts(v) if isinstance(v, dict) else v for k, v in d.items()
                if not (k.endswith("_s") and "time" in k) and k != "quality_over_time"}

    j["stats_counts"] = counts(stats)
    return j
