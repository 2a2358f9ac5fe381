"""Runs campaign jobs: one job is `graspsim plan`, then as the spec's steps ask `validate`,
`simulate` (a plan that was validated is simulated only when valid) and `render` (the grasp,
and the lift test's last frame), in a temporary folder renamed to OUT/jobs/ID when done; then
one result line. The local pool runs jobs on worker threads (each job is child processes)."""
import glob
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

from . import store

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# Children of this process, so that a SIGTERM / SIGINT ends them too (a cancelled campaign
# leaves no graspsim running and no result line for the jobs it cut short).
_children = set()
_children_lock = threading.Lock()
_stopping = threading.Event()


class JobFailed(Exception):
    def __init__(self, step, message, exit_code):
        super().__init__(message)
        self.step, self.exit_code = step, exit_code


def find_graspsim(given=None, spec=None):
    """--graspsim, else the spec's `graspsim`, else $GRASPSIM, else build/tools/graspsim, else PATH.
    Returns (path, None) or (None, message)."""
    for where, path in (("--graspsim", given), ("the spec's graspsim", spec and spec.graspsim), ("$GRASPSIM", os.environ.get("GRASPSIM"))):
        if path:
            if os.path.isfile(path) and os.access(path, os.X_OK):
                return os.path.abspath(path), None
            return None, f"{where}: '{path}' is not an executable file"
    built = os.path.join(ROOT, "build", "tools", "graspsim")
    if os.access(built, os.X_OK):
        return built, None
    on_path = shutil.which("graspsim")
    if on_path:
        return on_path, None
    return None, f"no graspsim: {built} is missing (run tools/build) and none is on the PATH"


def _run(cmd, step, deadline):
    if _stopping.is_set():
        raise JobFailed(step, "campaign stopped", None)
    left = deadline - time.monotonic()
    if left <= 0:
        raise JobFailed(step, "job time-out before this step", 124)
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    with _children_lock:
        _children.add(p)
    try:
        out, err = p.communicate(timeout=left)
    except subprocess.TimeoutExpired:
        p.kill()
        p.communicate()
        raise JobFailed(step, "job time-out (the spec's job_timeout): killed", 124)
    finally:
        with _children_lock:
            _children.discard(p)
    if _stopping.is_set():
        raise JobFailed(step, "campaign stopped", p.returncode)
    return p.returncode, out, err


def _last_line(text):
    lines = [l for l in (text or "").strip().splitlines() if l.strip()]
    return lines[-1] if lines else ""


def run_job(job, out, graspsim):
    """Runs one job; returns its record (never raises for a failing step)."""
    t0 = time.monotonic()
    deadline = t0 + job["job_timeout"]
    final = os.path.join(out, "jobs", job["id"])
    tmp = os.path.join(out, "jobs", f".{job['id']}.tmp-{socket.gethostname()}-{os.getpid()}-{threading.get_ident()}")
    for old in glob.glob(os.path.join(out, "jobs", f".{glob.escape(job['id'])}.tmp-*")):
        shutil.rmtree(old, ignore_errors=True)
    os.makedirs(tmp)
    rec = {k: job[k] for k in ("id", "scene", "scene_file", "planner", "planner_name", "planner_args", "criterion", "criterion_name",
                               "min_quality", "seed", "steps")}
    rec.update(ok=True, error=None, exit_code=None, failed_step=None, status=None, valid=None, held=None, verdict=None,
               dir=os.path.join("jobs", job["id"]), files={}, host=socket.gethostname())
    scene, plan = job["scene_file"], os.path.join(tmp, "plan.json")
    try:
        cmd = [graspsim, "plan", scene, "--out", plan, "--seed", str(job["seed"]), "--planner", job["planner"],
               "--timeout", str(job["budget"]["timeout"]), "--iterations", str(job["budget"]["iterations"]), "--quiet"]
        if job["planner"] not in ("rrt", "ik-rrt"):
            cmd += ["--criterion", job["criterion"]]
        cmd += ["--min-quality", str(job["min_quality"])] + job["planner_args"]
        rc, _, err = _run(cmd, "plan", deadline)
        if rc not in (0, 1):
            raise JobFailed("plan", _last_line(err) or f"graspsim plan exited {rc}", rc)
        with open(plan) as f:
            p = json.load(f)
        rec["files"]["plan"] = "plan.json"
        rec["status"] = p["status"]
        s = p.get("stats", {})
        rec["total_time_s"] = s.get("total_time_s")
        rec["stats"] = {k: s.get(k) for k in ("total_time_s", "rrt_time_s", "approach_time_s", "score_time_s", "nodes",
                                              "approach_trajectories", "grasp_scores", "iterations", "quality_over_time",
                                              "approach_sphere_counts")}
        rec["stats"]["extra"] = s.get("extra", {})
        g = p.get("grasp", {}) if p["status"] == "success" else {}
        rec["quality"], rec["lift_margin"], rec["epsilon"] = g.get("quality"), g.get("lift_margin"), g.get("epsilon")
        success = p["status"] == "success"
        simulate = success and "simulate" in job["steps"]
        if success and "validate" in job["steps"]:
            rc, text, err = _run([graspsim, "validate", scene, plan, "--json"], "validate", deadline)
            if rc not in (0, 1):
                raise JobFailed("validate", _last_line(err) or f"graspsim validate exited {rc}", rc)
            v = json.loads(text)
            rec["valid"] = bool(v["valid"])
            rec["problems"] = v.get("problems", [])[:5]
            simulate = simulate and rec["valid"]
        frames = os.path.join(tmp, "frames")
        if simulate:
            cmd = [graspsim, "simulate", scene, plan, "--out", tmp, "--json"]
            if "render" in job["steps"]:
                cmd += ["--frames", frames, "--fps", "2"]
            rc, _, err = _run(cmd, "simulate", deadline)
            if rc not in (0, 1):
                raise JobFailed("simulate", _last_line(err) or f"graspsim simulate exited {rc}", rc)
            with open(os.path.join(tmp, "verdict.json")) as f:
                verdict = json.load(f)
            verdict.pop("plan", None)
            rec["verdict"] = verdict
            rec["held"] = bool(verdict.get("held"))
            rec["files"]["verdict"] = "verdict.json"
            replay = os.path.join(tmp, "replay.json")
            if os.path.exists(replay):
                os.remove(replay)  # the recorded states: large, and the frames say it for people
            pngs = sorted(glob.glob(os.path.join(frames, "frame_*.png")))
            if pngs:
                os.replace(pngs[-1], os.path.join(tmp, "last_frame.png"))
                rec["files"]["last_frame"] = "last_frame.png"
            shutil.rmtree(frames, ignore_errors=True)
        if success and "render" in job["steps"]:
            rc, _, err = _run([graspsim, "render", scene, "--plan", plan, "--state", "grasp", "--width", "480", "--height",
                               "360", "--out", os.path.join(tmp, "grasp.png")], "render", deadline)
            if rc != 0:
                raise JobFailed("render", _last_line(err) or f"graspsim render exited {rc}", rc)
            rec["files"]["grasp"] = "grasp.png"
    except JobFailed as e:
        rec.update(ok=False, error=str(e), exit_code=e.exit_code, failed_step=e.step)
    except (OSError, ValueError, KeyError, TypeError) as e:
        rec.update(ok=False, error=f"{type(e).__name__}: {e}", exit_code=None, failed_step=rec.get("failed_step") or "campaign")
    rec["wall_s"] = round(time.monotonic() - t0, 3)
    rec["finished_at"] = time.time()
    if _stopping.is_set():
        shutil.rmtree(tmp, ignore_errors=True)
        return None  # cut short by a cancel: no line, so the rerun runs it again
    shutil.rmtree(final, ignore_errors=True)
    os.replace(tmp, final)
    return rec


def pending(jobs, out, retry_failed=False):
    done, _ = store.latest(out)
    return [j for j in jobs if j["id"] not in done or (retry_failed and not done[j["id"]].get("ok"))]


def _stop(signum, _frame):
    _stopping.set()
    with _children_lock:
        for p in list(_children):
            try:
                p.kill()
            except OSError:
                pass
    raise KeyboardInterrupt


def _fmt(seconds):
    seconds = int(round(seconds))
    return f"{seconds // 3600}:{seconds // 60 % 60:02d}:{seconds % 60:02d}"


def run_local(jobs, out, graspsim, workers=2, retry_failed=False, progress=True, label="campaign"):
    """Runs the pending jobs on `workers` threads, one shard per worker. Returns (done, failed,
    skipped). A progress line on stderr: jobs done / failed / ETA."""
    todo = pending(jobs, out, retry_failed)
    skipped = len(jobs) - len(todo)
    os.makedirs(os.path.join(out, "jobs"), exist_ok=True)
    counts = {"done": 0, "failed": 0}
    lock = threading.Lock()
    t0 = time.monotonic()
    tty = sys.stderr.isatty()
    shown = {}

    def show(final=False):
        if not progress:
            return
        n = counts["done"] + counts["failed"]
        el = time.monotonic() - t0
        eta = _fmt(el / n * (len(todo) - n)) if n else "?"
        width = 30
        bar = "#" * (width * n // max(len(todo), 1))
        line = (f"{label}: [{bar:<{width}}] {n}/{len(todo)} jobs, {counts['failed']} failed, "
                f"{skipped} already done, elapsed {_fmt(el)}, ETA {eta}")
        if tty:
            print("\r" + line, end="\n" if final else "", file=sys.stderr, flush=True)
        elif (final or n == len(todo) or n % max(1, len(todo) // 20) == 0) and shown.get("n") != n:
            shown["n"] = n  # without a terminal: one line per step of 5 %, none twice
            print(line, file=sys.stderr, flush=True)

    shards = [store.default_shard(f"local-w{k}") for k in range(workers)]
    local = threading.local()
    slot = iter(range(workers))
    slot_lock = threading.Lock()

    def work(job):
        if _stopping.is_set():
            return
        if not hasattr(local, "shard"):
            with slot_lock:
                local.shard = shards[next(slot)]
        rec = run_job(job, out, graspsim)
        if rec is None:
            return
        store.append_record(out, local.shard, rec)
        with lock:
            counts["done" if rec["ok"] else "failed"] += 1
            show()

    old = {s: signal.signal(s, _stop) for s in (signal.SIGTERM, signal.SIGINT)}
    show()
    pool = ThreadPoolExecutor(max_workers=workers)
    try:
        for f in [pool.submit(work, j) for j in todo]:
            f.result()
        pool.shutdown()
    except KeyboardInterrupt:
        _stopping.set()
        pool.shutdown(cancel_futures=True)
        print(f"\n{label}: stopped; finished jobs are kept, a rerun runs the rest", file=sys.stderr)
        raise SystemExit(130)
    finally:
        for s, h in old.items():
            signal.signal(s, h)
    show(final=True)
    return counts["done"], counts["failed"], skipped
