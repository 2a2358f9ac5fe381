#!/usr/bin/python3
"""Tests of tools/campaign and tools/report on the real graspsim program ($GRASPSIM), with fast
scenes and small budgets. ctest runs each test on its own: campaign_test.py Class.test_name.
A test that cannot run here (no GNU parallel, no Chromium, Slurm daemons that cannot start)
prints SKIPPED: and the reason, which ctest reports as skipped.
Outputs stay in $CAMPAIGN_TEST_OUT (default /tmp/graspsim-campaign-test): the report's
screenshot among them."""
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CAMPAIGN = os.path.join(ROOT, "tools", "campaign")
REPORT = os.path.join(ROOT, "tools", "report")
PY = "/usr/bin/python3"
KEEP = os.environ.get("CAMPAIGN_TEST_OUT", "/tmp/graspsim-campaign-test")
sys.path.insert(0, os.path.join(ROOT, "tools"))
from campaign_lib import store  # noqa: E402


def skip(reason):
    print(f"SKIPPED: {reason}", flush=True)
    raise unittest.SkipTest(reason)


# Fast jobs: reference_can plans in well under a second; the lift test takes a few seconds.
FAST = """name: {name}
scenes: [{scenes}]
criteria: [{criteria}]
seeds: {seeds}
budget: {{timeout: 5}}
steps: [{steps}]
job_timeout: 120
"""


class Base(unittest.TestCase):
    def setUp(self):
        if not os.environ.get("GRASPSIM") or not os.access(os.environ["GRASPSIM"], os.X_OK):
            self.fail("set GRASPSIM to the graspsim program (ctest does)")
        os.makedirs(KEEP, exist_ok=True)
        name = self.id().split(".")[-1]
        for old in os.listdir(KEEP):  # the previous run's folder of this test
            if old.startswith(name + "-"):
                shutil.rmtree(os.path.join(KEEP, old), ignore_errors=True)
        self.dir = tempfile.mkdtemp(prefix=name + "-", dir=KEEP)
        self.out = os.path.join(self.dir, "out")

    def spec(self, name="t", scenes="reference_can", criteria="force-closure", seeds="{first: 1, count: 2}",
             steps="plan, validate, simulate", extra=""):
        path = os.path.join(self.dir, name + ".yaml")
        with open(path, "w") as f:
            f.write(FAST.format(name=name, scenes=scenes, criteria=criteria, seeds=seeds, steps=steps) + extra)
        return path

    def campaign(self, *args, check=True, **kw):
        r = subprocess.run([PY, CAMPAIGN] + [str(a) for a in args], capture_output=True, text=True, **kw)
        if check and r.returncode not in (0, 1):
            self.fail(f"campaign {args} exited {r.returncode}: {r.stderr}")
        return r

    def job_ids(self, spec):
        return self.campaign("jobs", spec).stdout.split()

    def assert_complete(self, spec, out):
        """Every job has exactly one complete line over all shards, and the merged file one per job."""
        ids = self.job_ids(spec)
        lines = {}
        for path in store.shard_files(out):
            recs, bad = store.read_lines(path)
            self.assertEqual(bad, 0, f"partial or corrupt lines in {path}")
            for r in recs:
                lines[r["id"]] = lines.get(r["id"], 0) + 1
        self.assertEqual(sorted(lines), sorted(ids))
        self.assertTrue(all(n == 1 for n in lines.values()), f"jobs run twice: {lines}")
        merged, bad = store.read_lines(os.path.join(out, "results.jsonl"))
        self.assertEqual((bad, [r["id"] for r in merged]), (0, ids))
        self.assertEqual([d for d in os.listdir(os.path.join(out, "jobs")) if d.startswith(".")], [],
                         "temporary job folders left behind")
        return merged


class SpecErrors(Base):
    def test_bad_specs_are_one_line_exit_2(self):
        cases = [("scenes: [no_such_scene]\n", "scenes[0]: no scene 'no_such_scene'"),
                 ("scenes: [reference_can]\nseeds: {count: 0}\n", "seeds.count"),
                 ("scenes: [reference_can]\nplanners: [{planner: frob}]\n", "planners[0].planner"),
                 ("scenes: [reference_can]\nplanners: [{planner: rrt, options: {no-such-option: 1}}]\n",
                  "'--no-such-option' is not a graspsim plan option"),
                 ("scenes: [reference_can]\nsteps: [validate]\n", "steps: must include plan"),
                 ("scenes: [reference_can]\ncriteria: [{criterion: lift, min-quality: -1}]\n", "criteria[0].min-quality"),
                 ("scenes: [reference_can\n", "not valid YAML"),
                 ("scenes: [reference_can]\nbudget: {timeout: 0}\n", "budget: a timeout of 0 needs"),
                 ("scene: [reference_can]\n", "scene: unknown field")]
        for text, expected in cases:
            path = os.path.join(self.dir, "bad.yaml")
            with open(path, "w") as f:
                f.write(text)
            r = self.campaign("run", path, "--out", self.out, check=False)
            self.assertEqual(r.returncode, 2, text)
            self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
            self.assertIn(path, r.stderr)
            self.assertIn(expected, r.stderr)
            self.assertNotIn("Traceback", r.stderr)
        r = self.campaign("run", os.path.join(self.dir, "missing.yaml"), check=False)
        self.assertEqual(r.returncode, 2)
        self.assertIn("cannot read", r.stderr)

    def test_ids_are_stable_and_follow_the_settings(self):
        a = self.job_ids(self.spec("a"))
        self.assertEqual(a, self.job_ids(self.spec("a")))
        self.assertEqual(len(a), 2)
        self.assertTrue(all(re.match(r"^reference_can\.grasp-rrt\.force-closure\.s[12]-[0-9a-f]{8}$", i) for i in a), a)
        b = self.job_ids(self.spec("b", extra="planners: [{planner: grasp-rrt, options: {grasp-probability: 0.2}}]\n"))
        self.assertEqual(len(set(a) & set(b)), 0, "changed options must give new ids")
        # A planner or criterion limited to some scenes runs there only.
        c = self.job_ids(self.spec("c", scenes="reference_can, compare_free", criteria="force-closure, "
                                   "{name: q1, min-quality: 0.1, scenes: [compare_free]}",
                                   extra="planners: [grasp-rrt, {planner: rrt, scenes: [compare_free]}]\n"))
        self.assertEqual(sorted({re.sub(r"\.s\d+-.*", "", i) for i in c}),
                         ["compare_free.grasp-rrt.force-closure", "compare_free.grasp-rrt.q1", "compare_free.rrt.force-closure",
                          "compare_free.rrt.q1", "reference_can.grasp-rrt.force-closure"])
        self.assertEqual(a, [i for i in c if i.startswith("reference_can.")], "ids must not depend on the other scenes")


class LocalPool(Base):
    def test_pool_runs_all_records_failures_and_resumes(self):
        spec = self.spec(criteria="force-closure, lift", extra="planners: [grasp-rrt, {name: broken, planner: grasp-rrt, "
                                                             "options: {grasp-probability: 5}}]\n")
        r = self.campaign("run", spec, "--out", self.out, "--jobs", 2)
        self.assertEqual(r.returncode, 1, r.stderr)  # the broken planner's jobs failed
        self.assertRegex(r.stderr, r"\] 8/8 jobs, 4 failed")
        self.assertIn("ETA", r.stderr)
        recs = self.assert_complete(spec, self.out)
        broken = [x for x in recs if x["planner_name"] == "broken"]
        good = [x for x in recs if x["planner_name"] == "grasp-rrt"]
        self.assertTrue(all(not x["ok"] and x["exit_code"] == 2 and x["failed_step"] == "plan"
                            and "--grasp-probability" in x["error"] for x in broken), broken)
        self.assertTrue(all(x["ok"] and x["status"] in ("success", "timeout") for x in good), good)
        for x in good:
            if x["status"] == "success":
                self.assertIsNotNone(x["valid"])
                self.assertTrue(os.path.isfile(os.path.join(self.out, x["dir"], "plan.json")))
                self.assertEqual(x["held"] is not None, bool(x["valid"]))
                self.assertTrue(x["stats"]["approach_sphere_counts"])
        # A rerun skips every finished job, failed ones included; --retry-failed reruns those.
        r = self.campaign("run", spec, "--out", self.out)
        self.assertIn("0/0 jobs", r.stderr)
        self.assertIn("8 already done", r.stderr)
        self.assert_complete(spec, self.out)
        r = self.campaign("run", spec, "--out", self.out, "--retry-failed")
        self.assertIn("4/4 jobs, 4 failed", r.stderr)

    def test_killed_campaign_resumes_without_partial_or_duplicate_lines(self):
        spec = self.spec(seeds="{first: 1, count: 6}")
        ids = self.job_ids(spec)
        p = subprocess.Popen([PY, CAMPAIGN, "run", spec, "--out", self.out, "--jobs", "2"], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, start_new_session=True)
        deadline = time.monotonic() + 90
        while time.monotonic() < deadline and len(store.latest(self.out)[0]) < 1:
            time.sleep(0.1)
        time.sleep(0.3)  # let the other worker be in the middle of a job
        os.killpg(p.pid, signal.SIGKILL)  # the whole campaign, graspsim children included, as a crash would
        p.wait()
        first, bad = store.latest(self.out)
        self.assertEqual(bad, 0)
        self.assertGreaterEqual(len(first), 1)
        self.assertLess(len(first), len(ids), "the kill came too late to test a resume")
        r = self.campaign("run", spec, "--out", self.out, "--jobs", 2)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn(f"{len(first)} already done", r.stderr)
        recs = self.assert_complete(spec, self.out)
        for x in recs:  # the jobs finished before the kill kept their lines
            if x["id"] in first:
                self.assertEqual(x["finished_at"], first[x["id"]]["finished_at"])

    def test_sigterm_stops_children_and_leaves_no_line_for_cut_jobs(self):
        spec = self.spec(seeds="{first: 1, count: 4}")
        p = subprocess.Popen([PY, CAMPAIGN, "run", spec, "--out", self.out, "--jobs", "2"], stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE, text=True, start_new_session=True)
        time.sleep(1.0)
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=30)
        self.assertEqual(p.returncode, 130, err)
        self.assertIn("a rerun runs the rest", err)
        left = subprocess.run(["pgrep", "-s", str(p.pid)], capture_output=True, text=True).stdout.split()
        self.assertEqual(left, [], "graspsim children still running after SIGTERM")
        recs, bad = store.latest(self.out)
        self.assertEqual(bad, 0)
        self.assertTrue(all(r["ok"] for r in recs.values()), "a cut job must not be recorded as failed")


class GnuParallel(Base):
    def test_parallel_local_and_sshlogin(self):
        if not shutil.which("parallel"):
            skip("GNU parallel is not installed (Debian package parallel)")
        spec = self.spec(seeds="{first: 1, count: 3}")
        r = self.campaign("parallel", spec, "--out", self.out, "--jobs", 2)
        self.assertEqual(r.returncode, 0, r.stderr + r.stdout)
        recs = self.assert_complete(spec, self.out)
        self.assertTrue(all(os.path.basename(p).startswith("parallel-") for p in store.shard_files(self.out)))
        self.assertTrue(all(x["ok"] for x in recs))
        # --sshlogin: ':' is this computer, reached through parallel's remote-login machinery
        # (--workdir, quoting) without ssh; more jobs (new seeds) run, finished ones are skipped.
        spec2 = self.spec(seeds="{first: 1, count: 4}")
        r = self.campaign("parallel", spec2, "--out", self.out, "--sshlogin", "2/:")
        self.assertEqual(r.returncode, 0, r.stderr + r.stdout)
        self.assertIn("1 of 4 jobs", r.stderr)
        self.assert_complete(spec2, self.out)


class Slurm(Base):
    def test_slurm_array_on_a_one_node_cluster(self):
        sys.path.insert(0, HERE)
        import slurm_local
        # In /tmp: munged's socket path must stay under the 108 bytes of a Unix socket address.
        cluster = slurm_local.LocalSlurm(tempfile.mkdtemp(prefix="graspsim-slurm-"))
        try:
            try:
                cluster.start()
            except slurm_local.Unavailable as e:
                skip(f"no local Slurm: {e}")
            spec = self.spec(seeds="{first: 1, count: 4}")
            # Submit, cancel the array once the first job has its line, submit the same script again.
            r = self.campaign("slurm", spec, "--out", self.out, "--tasks", 2, "--submit", env=cluster.env, timeout=60)
            self.assertEqual(r.returncode, 0, r.stderr + r.stdout)
            array = re.search(r"submitted Slurm job (\d+)", r.stdout).group(1)
            deadline = time.monotonic() + 60
            while time.monotonic() < deadline and not store.latest(self.out)[0]:
                time.sleep(0.2)
            subprocess.run(["scancel", array], env=cluster.env, check=True)
            while time.monotonic() < deadline and subprocess.run(["squeue", "-h", "-j", array], env=cluster.env,
                                                                 capture_output=True, text=True).stdout.strip():
                time.sleep(0.2)
            first, bad = store.latest(self.out)
            self.assertEqual(bad, 0)
            self.assertGreaterEqual(len(first), 1)
            self.assertLess(len(first), 4, "the array finished before the cancel: nothing left to resume")
            r = self.campaign("slurm", spec, "--out", self.out, "--tasks", 2, "--submit", "--wait", env=cluster.env,
                              timeout=120)
            self.assertEqual(r.returncode, 0, r.stderr + r.stdout)
            recs = self.assert_complete(spec, self.out)
            self.assertTrue(all(x["ok"] for x in recs))
            for x in recs:
                if x["id"] in first:  # finished before the cancel: not run again
                    self.assertEqual(x["finished_at"], first[x["id"]]["finished_at"])
            self.assertTrue(all(os.path.basename(p).startswith("slurm-") for p in store.shard_files(self.out)))
            with open(os.path.join(self.out, "campaign.sbatch")) as f:
                self.assertIn("#SBATCH --array=0-1", f.read())
        finally:
            cluster.stop()
            shutil.rmtree(cluster.d, ignore_errors=True)


class Report(Base):
    def test_report_page_loads_in_headless_chromium(self):
        chromium = shutil.which("chromium") or shutil.which("chromium-browser")
        if not chromium:
            skip("chromium is not installed (Debian package chromium)")
        # kitchen_drawer_cup drops some force-closure grasps (thumbnails); compare_free has Table II.
        spec = self.spec(scenes="kitchen_drawer_cup, compare_free", seeds="{first: 1, count: 2}",
                         steps="plan, validate, simulate, render",
                         extra="planners: [grasp-rrt, {planner: rrt, options: {grasp-count: 5}}]\n")
        self.campaign("run", spec, "--out", self.out, "--jobs", 2)
        recs = self.assert_complete(spec, self.out)
        page = os.path.join(self.dir, "report")
        r = subprocess.run([PY, REPORT, self.out, "--out", page], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        index = os.path.join(page, "index.html")
        dropped = [x for x in recs if x.get("held") is False]
        self.assertGreater(len(dropped), 0, "no dropped lift test to show a thumbnail of (seeds 1-2 used to drop)")
        dom = self.dump_dom(chromium, index)
        attrs = dict(re.findall(r'data-([a-z-]+)="([^"]*)"', re.search(r"<body[^>]*>", dom).group(0)))
        self.assertEqual(attrs.get("checked"), "yes", "the page's check script did not run")
        self.assertGreaterEqual(int(attrs["images"]), 5 + len(dropped))
        self.assertEqual(attrs["images-loaded"], attrs["images"], f"broken images: {attrs['images-broken']}")
        rows = dict(t.split(":") for t in attrs["table-rows"].split())
        self.assertGreaterEqual(int(rows["t1"]), 6 + 1)  # the paper's six rows and ours
        self.assertEqual(int(rows["rates"]), 4)  # (kitchen_drawer_cup, compare_free) x (grasp-rrt, rrt)
        self.assertGreaterEqual(int(rows["t2"]), 3)
        self.assertEqual(dom.count('src="thumbs/'), len(dropped))
        shot = os.path.join(KEEP, "report-screenshot.png")
        subprocess.run([chromium, "--headless", "--disable-gpu", "--no-sandbox", f"--screenshot={shot}",
                        "--window-size=1400,5000", "file://" + index], capture_output=True, timeout=60)
        self.assertTrue(os.path.getsize(shot) > 10000, "no screenshot")
        print(f"screenshot: {shot}")
        # The check sees a broken image: the test can fail.
        os.remove(os.path.join(page, "time_box.png"))
        attrs = dict(re.findall(r'data-([a-z-]+)="([^"]*)"', self.dump_dom(chromium, index)))
        self.assertEqual(attrs["images-broken"], "time_box.png")

    def dump_dom(self, chromium, index):
        r = subprocess.run([chromium, "--headless", "--disable-gpu", "--no-sandbox", "--virtual-time-budget=10000",
                            "--dump-dom", "file://" + index], capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        return r.stdout

    def test_bad_results_are_one_line_exit_2(self):
        r = subprocess.run([PY, REPORT, os.path.join(self.dir, "nope"), "--out", self.dir], capture_output=True, text=True)
        self.assertEqual((r.returncode, len(r.stderr.strip().splitlines())), (2, 1), r.stderr)
        bad = os.path.join(self.dir, "x.jsonl")
        with open(bad, "w") as f:
            f.write(json.dumps({"id": "a"}) + "\n")
        r = subprocess.run([PY, REPORT, bad, "--out", self.dir], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        self.assertIn("not a campaign result", r.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
