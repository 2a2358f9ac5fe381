"""Campaign spec: a YAML file that expands into jobs with stable ids.

    name: table1                   # optional, names the Slurm job and the report
    scenes: [kitchen_drawer_cup, reference_can]   # names in scenes/ or files (relative to the spec)
    planners:                      # default: [grasp-rrt]
      - grasp-rrt                  # a graspsim planner: grasp-rrt, bimanual, rrt, ik-rrt
      - {name: rrt-50, planner: rrt, options: {grasp-count: 50}, scenes: [reference_can]}
    criteria:                      # default: [force-closure]
      - force-closure
      - {name: rho-0.08, criterion: force-closure, min-quality: 0.08}
      - lift
    seeds: {first: 1, count: 50}   # or a list: [1, 2, 3]
    budget: {timeout: 10, iterations: 0}   # every plan's budget (a planner's options override it)
    steps: [plan, validate, simulate, render]   # default: plan, validate, simulate
    job_timeout: 900               # wall seconds per job before it is killed and recorded as failed

A planner's `options` are `graspsim plan` options without the dashes (true: a flag; false: left
out); `args` is a list of raw extra arguments. A planner or criterion with `scenes` applies to
those of the spec's scenes only; the others apply to every scene. A job is one (scene, planner, criterion, seed);
its id reads `scene.planner.criterion.sSEED-HASH`, the hash over everything that decides its
result, so a job whose settings changed is not taken for done.
Errors are SpecError("FILE: FIELD: what is wrong"), reported as one line with exit status 2.
"""
import hashlib
import json
import os
import re

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STEPS = ("plan", "validate", "simulate", "render")
PLANNERS = ("grasp-rrt", "bimanual", "rrt", "ik-rrt")
CRITERIA = ("force-closure", "lift")
NAME = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.+-]*$")
OPTION = re.compile(r"^[a-z][a-z0-9-]*$")
KEYS = {"name", "scenes", "planners", "criteria", "seeds", "budget", "steps", "job_timeout", "graspsim"}


class SpecError(Exception):
    """A bad spec: the message names the file and the field."""


def _num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


class Spec:
    def __init__(self, data, path):
        self.path = os.path.abspath(path)
        self.file = path
        if not isinstance(data, dict):
            self.fail("", "must be a mapping (scenes, planners, criteria, seeds, steps)")
        for k in data:
            if k not in KEYS:
                self.fail(str(k), f"unknown field (expected one of {', '.join(sorted(KEYS))})")
        self.name = data.get("name", os.path.splitext(os.path.basename(path))[0])
        if not isinstance(self.name, str) or not NAME.match(self.name):
            self.fail("name", "must be a word of letters, digits, _ . + -")
        self.graspsim = data.get("graspsim")
        if self.graspsim is not None and not isinstance(self.graspsim, str):
            self.fail("graspsim", "must be a path")
        if self.graspsim:
            self.graspsim = self._relative(self.graspsim)
        self.scenes = self._scenes(data.get("scenes"))
        self.planners = self._planners(data.get("planners", ["grasp-rrt"]))
        self.criteria = self._criteria(data.get("criteria", ["force-closure"]))
        self.seeds = self._seeds(data.get("seeds", {"first": 1, "count": 1}))
        self.budget = self._budget(data.get("budget", {"timeout": 10}))
        self.steps = self._steps(data.get("steps", ["plan", "validate", "simulate"]))
        jt = data.get("job_timeout", 900)
        if not _num(jt) or not (0 < jt <= 7 * 86400):
            self.fail("job_timeout", "must be a number of seconds in (0, 604800]")
        self.job_timeout = float(jt)

    def fail(self, field, message):
        raise SpecError(f"{self.file}: {field + ': ' if field else ''}{message}")

    def _relative(self, p):
        return p if os.path.isabs(p) else os.path.normpath(os.path.join(os.path.dirname(self.path), p))

    def _scenes(self, v):
        if not isinstance(v, list) or not v:
            self.fail("scenes", "must be a non-empty list of scene names or files")
        out, seen = [], set()
        for i, s in enumerate(v):
            if not isinstance(s, str) or not s:
                self.fail(f"scenes[{i}]", "must be a scene name or file")
            if s.endswith((".yaml", ".yml")) or "/" in s:
                path = self._relative(s)
            else:
                path = os.path.join(ROOT, "scenes", s + ".yaml")
            if not os.path.isfile(path):
                self.fail(f"scenes[{i}]", f"no scene '{s}' ({path} does not exist)")
            name = os.path.splitext(os.path.basename(path))[0]
            if name in seen:
                self.fail(f"scenes[{i}]", f"scene '{name}' is listed twice")
            seen.add(name)
            out.append((name, path))
        return out

    def _planners(self, v):
        if not isinstance(v, list) or not v:
            self.fail("planners", "must be a non-empty list")
        out, seen = [], set()
        for i, p in enumerate(v):
            where = f"planners[{i}]"
            if isinstance(p, str):
                p = {"planner": p}
            if not isinstance(p, dict):
                self.fail(where, "must be a planner name or a mapping {name, planner, options, args}")
            for k in p:
                if k not in ("name", "planner", "options", "args", "scenes"):
                    self.fail(f"{where}.{k}", "unknown field (expected name, planner, options, args, scenes)")
            planner = p.get("planner", p.get("name"))
            if planner not in PLANNERS:
                self.fail(f"{where}.planner", f"unknown planner {planner!r} (expected one of {', '.join(PLANNERS)})")
            name = p.get("name", planner)
            if not isinstance(name, str) or not NAME.match(name):
                self.fail(f"{where}.name", "must be a word of letters, digits, _ . + -")
            if name in seen:
                self.fail(f"{where}.name", f"'{name}' is used twice")
            seen.add(name)
            opts = p.get("options", {}) or {}
            if not isinstance(opts, dict):
                self.fail(f"{where}.options", "must be a mapping of graspsim plan options")
            args = []
            for k, val in opts.items():
                if not isinstance(k, str) or not OPTION.match(k):
                    self.fail(f"{where}.options.{k}", "must be a graspsim plan option name without dashes")
                if k in ("out", "seed", "planner", "criterion", "quiet"):
                    self.fail(f"{where}.options.{k}", "is set by the campaign")
                if val is True:
                    args.append(f"--{k}")
                elif val is False or val is None:
                    pass
                elif _num(val) or isinstance(val, str):
                    args += [f"--{k}", str(val)]
                else:
                    self.fail(f"{where}.options.{k}", "must be a number, a string or true/false")
            raw = p.get("args", []) or []
            if not isinstance(raw, list) or not all(isinstance(a, (str, int, float)) and not isinstance(a, bool) for a in raw):
                self.fail(f"{where}.args", "must be a list of strings")
            out.append({"name": name, "planner": planner, "args": args + [str(a) for a in raw],
                        "scenes": self._only(p, where)})
        return out

    def _criteria(self, v):
        if not isinstance(v, list) or not v:
            self.fail("criteria", "must be a non-empty list")
        out, seen = [], set()
        for i, c in enumerate(v):
            where = f"criteria[{i}]"
            if isinstance(c, str):
                c = {"criterion": c}
            if not isinstance(c, dict):
                self.fail(where, "must be force-closure, lift or a mapping {name, criterion, min-quality}")
            for k in c:
                if k not in ("name", "criterion", "min-quality", "scenes"):
                    self.fail(f"{where}.{k}", "unknown field (expected name, criterion, min-quality, scenes)")
            crit = c.get("criterion", "force-closure")
            if crit not in CRITERIA:
                self.fail(f"{where}.criterion", f"unknown criterion {crit!r} (expected force-closure or lift)")
            q = c.get("min-quality", 0)
            if not _num(q) or not (0 <= q < 1e6):
                self.fail(f"{where}.min-quality", "must be a number >= 0")
            name = c.get("name", crit if q == 0 else f"{crit}-q{q:g}")
            if not isinstance(name, str) or not NAME.match(name):
                self.fail(f"{where}.name", "must be a word of letters, digits, _ . + -")
            if name in seen:
                self.fail(f"{where}.name", f"'{name}' is used twice")
            seen.add(name)
            out.append({"name": name, "criterion": crit, "min_quality": float(q), "scenes": self._only(c, where)})
        return out

    def _only(self, entry, where):
        """An entry's optional `scenes`: the spec's scenes it applies to (None: all)."""
        if "scenes" not in entry:
            return None
        v = entry["scenes"]
        names = [n for n, _ in self.scenes]
        if not isinstance(v, list) or not v:
            self.fail(f"{where}.scenes", "must be a non-empty list of the spec's scene names")
        for i, n in enumerate(v):
            if n not in names:
                self.fail(f"{where}.scenes[{i}]", f"'{n}' is not one of the spec's scenes ({', '.join(names)})")
        return set(v)

    def _seeds(self, v):
        if isinstance(v, list):
            if not v or not all(isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in v):
                self.fail("seeds", "must be a non-empty list of integers >= 0, or {first, count}")
            if len(set(v)) != len(v):
                self.fail("seeds", "lists a seed twice")
            return list(v)
        if isinstance(v, dict):
            for k in v:
                if k not in ("first", "count"):
                    self.fail(f"seeds.{k}", "unknown field (expected first, count)")
            first, count = v.get("first", 1), v.get("count")
            if not isinstance(first, int) or isinstance(first, bool) or first < 0:
                self.fail("seeds.first", "must be an integer >= 0")
            if not isinstance(count, int) or isinstance(count, bool) or not (1 <= count <= 1_000_000):
                self.fail("seeds.count", "must be an integer in [1, 1000000]")
            return list(range(first, first + count))
        self.fail("seeds", "must be a list of integers or {first, count}")

    def _budget(self, v):
        if not isinstance(v, dict):
            self.fail("budget", "must be a mapping {timeout, iterations}")
        for k in v:
            if k not in ("timeout", "iterations"):
                self.fail(f"budget.{k}", "unknown field (expected timeout, iterations)")
        t, it = v.get("timeout", 10), v.get("iterations", 0)
        if not _num(t) or not (0 <= t <= 86400):
            self.fail("budget.timeout", "must be seconds in [0, 86400]")
        if not isinstance(it, int) or isinstance(it, bool) or it < 0:
            self.fail("budget.iterations", "must be an integer >= 0")
        if t == 0 and it == 0:
            self.fail("budget", "a timeout of 0 needs an iteration budget")
        return {"timeout": float(t), "iterations": it}

    def _steps(self, v):
        if not isinstance(v, list) or not v:
            self.fail("steps", f"must be a non-empty list of {', '.join(STEPS)}")
        for i, s in enumerate(v):
            if s not in STEPS:
                self.fail(f"steps[{i}]", f"unknown step {s!r} (expected {', '.join(STEPS)})")
        if "plan" not in v:
            self.fail("steps", "must include plan (every other step reads the plan)")
        return [s for s in STEPS if s in v]

    def jobs(self):
        """All jobs in a fixed order: scene, planner, criterion, seed."""
        out = []
        for scene, scene_path in self.scenes:
            for p in self.planners:
                if p["scenes"] is not None and scene not in p["scenes"]:
                    continue
                for c in self.criteria:
                    if c["scenes"] is not None and scene not in c["scenes"]:
                        continue
                    for seed in self.seeds:
                        job = {"scene": scene, "scene_file": scene_path, "planner_name": p["name"], "planner": p["planner"],
                               "planner_args": p["args"], "criterion_name": c["name"], "criterion": c["criterion"],
                               "min_quality": c["min_quality"], "seed": seed, "budget": self.budget, "steps": self.steps,
                               "job_timeout": self.job_timeout}
                        key = {k: v for k, v in job.items() if k != "scene_file"}
                        key["scene_file"] = os.path.relpath(scene_path, ROOT)
                        h = hashlib.sha1(json.dumps(key, sort_keys=True).encode()).hexdigest()[:8]
                        job["id"] = f"{scene}.{p['name']}.{c['name']}.s{seed}-{h}"
                        out.append(job)
        return out


def load(path):
    """Reads and checks a spec file; raises SpecError with a one-line message."""
    try:
        import yaml
    except ImportError:
        raise SpecError("the campaign needs PyYAML (Debian python3-yaml) for /usr/bin/python3")
    try:
        with open(path) as f:
            data = yaml.safe_load(f)
    except OSError as e:
        raise SpecError(f"{path}: cannot read: {e.strerror}")
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"line {mark.line + 1}: " if mark else ""
        raise SpecError(f"{path}: {where}not valid YAML: {getattr(e, 'problem', None) or e}")
    return Spec(data, path)


def from_dict(data, path):
    """A spec built in a program (tools/plan-and-verify); `path` names it in messages."""
    return Spec(data, path)


def check_planner_options(spec, graspsim):
    """Every planner option must be one `graspsim plan` knows: a misspelt option is a spec error
    here, not a failed job per seed."""
    import subprocess
    text = subprocess.run([graspsim, "plan", "--help"], capture_output=True, text=True).stdout
    known = set(re.findall(r"(--[a-z][a-z0-9-]*)", text))
    if not known:
        return
    for i, p in enumerate(spec.planners):
        for a in p["args"]:
            if a.startswith("--") and a.split("=")[0] not in known:
                spec.fail(f"planners[{i}]", f"'{a}' is not a graspsim plan option (graspsim plan --help)")
