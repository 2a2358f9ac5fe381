"""Bad input raises graspsim.Error naming the file and the field (as the CLI's messages do);
a timeout is a status, not an error."""

import json

import pytest

import graspsim
from conftest import REFERENCE_CAN, ROOT, cli


def test_error_is_an_exception_but_not_a_runtime_error():
    assert issubclass(graspsim.Error, Exception) and not issubclass(graspsim.Error, RuntimeError)


def test_missing_and_malformed_scene(tmp_path):
    with pytest.raises(graspsim.Error, match="nope.yaml"):
        graspsim.Scene.load(str(tmp_path / "nope.yaml"))
    bad = tmp_path / "bad.yaml"
    robots = str(ROOT / "robots")
    bad.write_text(open(REFERENCE_CAN).read().replace("../robots", robots).replace("Elbow_L: 0.55", "Elbow_L: fast"))
    with pytest.raises(graspsim.Error) as e:
        graspsim.Scene.load(str(bad))
    assert "bad.yaml" in str(e.value) and "Elbow_L" in str(e.value)
    # The file and the field as attributes, so a script need not parse the message.
    assert e.value.where == str(bad) and "Elbow_L" in e.value.problem
    # The CLI says the same.
    r = cli("info", bad, check=False)
    assert r.returncode == 2 and str(e.value) in r.stderr


def test_bad_plan_json_names_file_and_field(cli_can_plan, tmp_path):
    j = json.loads(cli_can_plan.read_text())
    j["arms"][0]["pruned_path"][1][0] = "x"
    with pytest.raises(graspsim.Error, match=r"my.json: arms\[0\]\.pruned_path\[1\]\[0\]: expected a number"):
        graspsim.Plan.from_json(json.dumps(j), "my.json")
    with pytest.raises(graspsim.Error) as e:
        graspsim.Plan.from_json(json.dumps(j), "my.json")
    assert e.value.where == "my.json" and e.value.problem.startswith("arms[0].pruned_path[1][0]:")
    with pytest.raises(graspsim.Error, match="missing.json"):
        graspsim.Plan.load(str(tmp_path / "missing.json"))
    # The CLI says the same about the same file.
    f = tmp_path / "my.json"
    f.write_text(json.dumps(j))
    r = cli("validate", REFERENCE_CAN, f, check=False)
    assert r.returncode == 2 and "arms[0].pruned_path[1][0]: expected a number" in r.stderr


def test_bad_options(can, cli_can_plan):
    plan = graspsim.Plan.load(str(cli_can_plan))
    cases = [
        (lambda: graspsim.plan(can, timeout=0, iterations=0), "--timeout: give a time-out or an iteration budget"),
        (lambda: graspsim.plan(can, timeout=float("nan")), "--timeout: must be a finite number of seconds"),
        (lambda: graspsim.plan(can, planner="magic"), "--planner: unknown planner 'magic'"),
        (lambda: graspsim.plan(can, criterion="vibes"), "--criterion"),
        (lambda: graspsim.plan(can, hand="middle", iterations=5), "--hand: unknown hand 'middle'"),
        (lambda: graspsim.plan(can, planner="rrt", criterion="lift"), "--criterion: the baselines"),
        (lambda: graspsim.plan(can, criterion="lift", min_lift_margin=0.0), "--min-lift-margin: must be a finite number > 0"),
        (lambda: can.robot.fk("no_such_group", [0.0]), "group: unknown group"),
        (lambda: can.robot.fk(can.groups["left"], [0.0]), "q: group 'torso_left_arm' has 10 joints, got 1 values"),
        (lambda: can.check([0.0, 1.0]), "q: the robot has 37 joints"),
        (lambda: graspsim.validate(can, plan, resolution=0.0), "--resolution"),
        (lambda: graspsim.simulate(can, plan, dt=1.0), "--dt: must be within"),
        (lambda: graspsim.simulate(can, plan, hold=-1.0), "--hold"),
        (lambda: graspsim.render(can, camera="top"), "--camera: unknown camera 'top'"),
        (lambda: graspsim.render(can, overlays=["tree"]), "--overlay: overlays show a plan"),
        (lambda: graspsim.render(can, plan, overlays=["teapot"]), "--overlay"),
        (lambda: graspsim.quality([[0, 0, 0, 0, 0, 0]]), "contact 0: n: zero-length normal"),
        (lambda: graspsim.quality([[0, 0, 0, 1, 0, 0]], mu=-1), "--mu: must be >= 0"),
    ]
    for call, message in cases:
        with pytest.raises(graspsim.Error) as e:
            call()
        assert message in str(e.value), (message, str(e.value))
        assert str(e.value) == (f"{e.value.where}: {e.value.problem}" if e.value.where else e.value.problem)
    # An option is named by the flag the CLI would take, as the message names it.
    with pytest.raises(graspsim.Error) as e:
        graspsim.plan(can, timeout=float("nan"))
    assert e.value.where == "--timeout" and e.value.problem.startswith("must be a finite number of seconds")


def test_a_plan_for_another_scene_is_bad_input(free, cli_can_plan):
    plan = graspsim.Plan.load(str(cli_can_plan))
    with pytest.raises(graspsim.Error, match="plan"):
        graspsim.simulate(free, plan, where=str(cli_can_plan))
    with pytest.raises(graspsim.Error):
        graspsim.validate(free, plan)


def test_timeout_is_a_status_not_an_error(can):
    plan = graspsim.plan(can, seed=1, iterations=3, timeout=0)
    assert plan.status == "timeout" and not plan.success and len(plan.grasp.contacts) == 0
