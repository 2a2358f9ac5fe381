"""The bindings read and write the CLI's JSON: plans round-trip byte for byte, and kinematics,
check, quality and the lift test's verdict give the numbers the CLI prints."""

import json

import numpy as np

import graspsim
from conftest import COMPARE_FREE, COMPARE_FREE_PLAN, REFERENCE_CAN, cli, cli_json


def test_cli_plan_round_trips_byte_for_byte(cli_can_plan, tmp_path):
    text = cli_can_plan.read_text()
    plan = graspsim.Plan.load(str(cli_can_plan))
    assert plan.to_json() + "\n" == text
    assert graspsim.Plan.from_json(text).to_json() + "\n" == text
    out = tmp_path / "again.json"
    plan.save(str(out))
    assert out.read_text() == text
    # The CLI reads what Python wrote.
    r = cli("validate", REFERENCE_CAN, out, "--json")
    assert r.returncode == 0 and json.loads(r.stdout)["valid"], r.stdout + r.stderr


def test_plan_fields_as_arrays(cli_can_plan):
    plan = graspsim.Plan.load(str(cli_can_plan))
    j = json.loads(cli_can_plan.read_text())
    assert plan.success and plan.status == j["status"] and plan.seed == j["seed"] == 1
    arm = j["arms"][0]
    assert plan.joint_names == arm["joint_names"]
    np.testing.assert_array_equal(plan.pruned_path, np.array(arm["pruned_path"]))
    np.testing.assert_array_equal(plan.arms[0].path, np.array(arm["path"]))
    contacts = plan.grasp.contacts
    np.testing.assert_array_equal(contacts.points, np.array([c["p"] for c in j["grasp"]["contacts"]]))
    np.testing.assert_array_equal(contacts.normals, np.array([c["n"] for c in j["grasp"]["contacts"]]))
    assert contacts.links == [c["link"] for c in j["grasp"]["contacts"]]
    assert plan.grasp.quality == j["grasp"]["quality"] and plan.grasp.hand_joint_values == j["grasp"]["hand_joint_values"]
    assert plan.stats == j["stats"]


def test_kinematics_as_the_cli_prints_it(can):
    robot = can.robot
    group = can.groups["left"]
    n = len(robot.groups[group])
    q = np.linspace(-0.2, 0.3, n)
    q_text = ",".join(repr(float(v)) for v in q)
    j = cli_json("kinematics", "--robot", robot.source, "--group", group, "--q", q_text, "--json")
    np.testing.assert_allclose(robot.fk(group, q), np.array(j["matrix"]), rtol=0, atol=1e-12)
    J = robot.jacobian(group, q)
    assert J.shape == (6, n)
    np.testing.assert_allclose(J, np.array(j["jacobian"]), rtol=0, atol=1e-12)
    # The Jacobian is the derivative of fk's position (finite differences).
    h = 1e-6
    for i in range(n):
        dq = np.zeros(n)
        dq[i] = h
        dp = (robot.fk(group, q + dq)[:3, 3] - robot.fk(group, q - dq)[:3, 3]) / (2 * h)
        np.testing.assert_allclose(dp, J[:3, i], atol=1e-6)


def test_check_as_the_cli_prints_it(can):
    group = can.groups["left"]
    names = can.robot.groups[group]
    index = [can.robot.joint_names.index(n) for n in names]
    start = can.start[index]
    for q in (start, start + 1.5):
        j = cli_json("check", REFERENCE_CAN, "--group", group, "--q", ",".join(repr(float(v)) for v in q), "--json")
        r = can.check(q, group=group)
        assert (r.valid, r.kind, r.detail) == (j["valid"], j["kind"], j["detail"])
        if not r.valid:
            assert list(r.pair) == j["pair"]
    assert can.check().valid and can.check(can.start).valid


def test_quality_as_the_cli_prints_it(cli_can_plan, tmp_path):
    plan = graspsim.Plan.load(str(cli_can_plan))
    contacts = [{"p": list(p), "n": list(n)} for p, n in zip(plan.grasp.contacts.points, plan.grasp.contacts.normals)]
    f = tmp_path / "contacts.json"
    f.write_text(json.dumps(contacts))
    assert graspsim.quality(contacts, mu=0.4, sides=6) == cli_json("quality", "--contacts", f, "--mu", "0.4", "--sides", "6", "--json")
    mesh = str(tmp_path.parent / "none.obj")  # an object mesh that does not exist is bad input
    try:
        graspsim.quality(plan.grasp.contacts, object=mesh)
        assert False, "no error"
    except graspsim.Error as e:
        assert "none.obj" in str(e)
    # The same set in the other accepted forms.
    a = graspsim.quality(plan.grasp.contacts)
    assert graspsim.quality(np.hstack([plan.grasp.contacts.points, plan.grasp.contacts.normals])) == a
    assert graspsim.quality((plan.grasp.contacts.points, plan.grasp.contacts.normals)) == a


def test_simulate_verdict_as_the_cli_prints_it(free):
    j = cli_json("simulate", COMPARE_FREE, COMPARE_FREE_PLAN, "--hold", "0.5", "--json")
    plan = graspsim.Plan.load(COMPARE_FREE_PLAN)
    v = graspsim.simulate(free, plan, hold=0.5, record=True, record_interval=0.1)
    mine = json.loads(v.to_json())
    for d in (mine, j):
        d.pop("wall_time_s")
    assert mine == j
    assert v.held == j["held"] and v.reason == j["reason"]
    # The recorded poses: one per instant, the last object pose near the final one.
    n = len(v.times)
    assert n >= 40 and v.q.shape == (n, free.robot.nq) and v.object_poses.shape == (n, 4, 4)
    hand = plan.arms[0].hand
    assert v.hand_poses[hand].shape == (n, 4, 4)
    assert np.linalg.norm(v.object_poses[-1][:3, 3] - v.final_object_pose[:3, 3]) < 0.01
    # Held: the object rose with the hand over the lift, within the 2 cm it may move in the hand
    # and still count as held (the verdict's max_slip; this bottle settles ~1 cm upward in the
    # hand early in the lift under the balanced squeeze).
    lift = [i for i, p in enumerate(v.phases) if p == "lift"]
    rise_hand = v.hand_poses[hand][-1][2, 3] - v.hand_poses[hand][lift[0]][2, 3]
    rise_object = v.object_poses[-1][2, 3] - v.object_poses[lift[0]][2, 3]
    assert rise_hand > 0.09 and abs(rise_object - rise_hand) < 0.02
