"""The same seed gives the same plan from Python as from the CLI, and a plan is checked by the
same validate."""

import json

import graspsim
from conftest import BUDGET, REFERENCE_CAN, cli, without_times


def test_same_seed_same_plan_as_the_cli(can, cli_can_plan):
    plan = graspsim.plan(can, save_search=True, **BUDGET)
    assert plan.success
    cli_plan = json.loads(cli_can_plan.read_text())
    mine = without_times(plan.to_json())
    assert mine == without_times(cli_plan)  # scene, seed, options, paths, grasp, search, counts


def test_other_seed_other_plan_and_lift_criterion(can, cli_can_plan, tmp_path):
    a = graspsim.plan(can, seed=2, iterations=3000, timeout=0)
    b = graspsim.plan(can, seed=2, iterations=3000, timeout=0)
    assert a.to_json() != cli_can_plan.read_text().rstrip("\n")
    assert without_times(a.to_json()) == without_times(b.to_json())
    lift = graspsim.plan(can, seed=1, iterations=3000, timeout=0, criterion="lift")
    out = tmp_path / "lift.json"
    cli("plan", REFERENCE_CAN, "--seed", "1", "--iterations", "3000", "--timeout", "0", "--criterion", "lift", "--quiet",
        "--out", out)
    assert without_times(lift.to_json()) == without_times(out.read_text())


def test_validate_finds_what_the_cli_finds(can, cli_can_plan, tmp_path):
    assert graspsim.validate(can, graspsim.Plan.load(str(cli_can_plan))) == []
    # A search stopped after 5 iterations: a timeout plan, which both report the same way.
    stopped = graspsim.plan(can, seed=1, iterations=5, timeout=0)
    assert stopped.status == "timeout" and not stopped.success
    f = tmp_path / "timeout.json"
    stopped.save(str(f))
    problems = graspsim.validate(can, stopped, where=str(f))
    r = cli("validate", REFERENCE_CAN, f, "--json")
    assert problems == ["plan status is 'timeout'"] == json.loads(r.stdout)["problems"] and r.returncode == 1
