"""The long calls release the GIL: two scenes plan on two threads at once with the plans they
give one after the other, Python keeps running meanwhile, and two lift tests on two threads
give the verdicts they give alone."""

import json
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import graspsim
from conftest import BUDGET, COMPARE_FREE_PLAN, without_times


def test_two_scenes_planned_on_two_threads(can, free):
    jobs = [(can, dict(BUDGET)), (free, dict(seed=3, iterations=4000, timeout=0.0))]
    alone = [without_times(graspsim.plan(s, **kw).to_json()) for s, kw in jobs]
    with ThreadPoolExecutor(2) as pool:
        futures = [pool.submit(graspsim.plan, s, **kw) for s, kw in jobs]
        together = [without_times(f.result().to_json()) for f in futures]
    assert together == alone
    assert together[0]["scene"] != together[1]["scene"]


def test_python_runs_while_a_plan_is_computed(free):
    span = {}

    def work():
        span["start"] = time.monotonic()
        # An anytime search: it runs its 0.2 s whatever the planner's speed.
        span["plan"] = graspsim.plan(free, seed=3, anytime=0.2)
        span["end"] = time.monotonic()

    t = threading.Thread(target=work)
    t.start()
    ticks = []
    while t.is_alive():
        ticks.append(time.monotonic())  # runs only while the planning thread does not hold the GIL
        time.sleep(0.001)
    t.join()
    assert span["plan"].success
    start, end = span["start"], span["end"]
    middle = [x for x in ticks if start + 0.25 * (end - start) < x < start + 0.75 * (end - start)]
    assert end - start > 0.02 and len(middle) >= 5, (end - start, len(middle))


def test_two_lift_tests_on_two_threads(free):
    plan = graspsim.Plan.load(COMPARE_FREE_PLAN)

    def verdict():
        j = json.loads(graspsim.simulate(free, plan, hold=0.5).to_json())
        j.pop("wall_time_s")
        return j

    alone = verdict()
    with ThreadPoolExecutor(2) as pool:
        together = [f.result() for f in [pool.submit(verdict), pool.submit(verdict)]]
    assert together == [alone, alone]


def test_renders_on_two_threads(can):
    kw = dict(camera="front", width=160, height=120)
    alone = graspsim.render(can, **kw)
    with ThreadPoolExecutor(2) as pool:
        images = [f.result() for f in [pool.submit(graspsim.render, can, **kw) for _ in range(4)]]
    assert all((img == alone).all() for img in images)
