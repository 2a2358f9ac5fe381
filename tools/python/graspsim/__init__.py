"""graspsim: simultaneous grasp and motion planning (Grasp-RRT), a Bullet lift test, OSMesa rendering.

Thin Python bindings over the C++ library that the ``graspsim`` program uses: the same calls,
the same seeds, the same JSON. SI units (m, rad, kg, s) throughout. Bad input raises
:class:`graspsim.Error`, whose message names the file and field (options are named as the
command line spells them, e.g. ``--timeout`` for ``timeout=``).

    import graspsim
    scene = graspsim.Scene.load("scenes/kitchen_drawer_cup.yaml")
    plan = graspsim.plan(scene, seed=1, criterion="lift")
    if plan.success:
        print(graspsim.validate(scene, plan), graspsim.simulate(scene, plan).held)

The long calls (Scene.load, plan, validate, simulate, render, quality) release the GIL, so a
thread pool can run several at once; rendering is serialized inside (one OSMesa render at a time).
"""

import json as _json

import numpy as _np

from ._graspsim import (  # noqa: F401  (re-exported)
    Arm,
    CheckResult,
    Contacts,
    Error,
    Grasp,
    Object,
    Plan,
    Robot,
    Scene,
    Verdict,
    read_png,
    render,
    simulate,
    validate,
)
from . import _graspsim

__all__ = [
    "Arm", "CheckResult", "Contacts", "Error", "Grasp", "Object", "Plan", "Robot", "Scene", "Verdict",
    "plan", "validate", "simulate", "render", "quality", "read_png",
]


def plan(scene, planner="grasp-rrt", seed=1, timeout=10.0, iterations=0, criterion="force-closure",
         min_quality=0.0, hand="", group="", preshape="", anytime=0.0, grasp_probability=0.1,
         edge_resolution=0.01, min_contacts=None, save_search=False, deterministic=False,
         single_hand_force_closure=False, min_contacts_per_hand=0, grasps="", reachability="",
         grasp_count=50, ik_probability=0.1, approach="learned", min_lift_margin=1.0):
    """Plans a reach-and-grasp motion, as ``graspsim plan`` does with the same options.

    planner: "grasp-rrt" (the bimanual Grasp-RRT for a scene whose task has two hands),
    "bimanual", "rrt" or "ik-rrt". timeout in s (0: none), iterations (0: unlimited): a plan
    stopped by the iteration budget depends only on the seed. criterion: "force-closure" or
    "lift"; min_lift_margin: the lift margin a lift-criterion grasp needs (``--min-lift-margin``).
    approach: "learned" (the default) or "paper" (the authors' grasp attempts, for their tables), as ``--approach``.
    Returns a :class:`Plan` (status "success" or "timeout"; a timeout is not an error).
    """
    return _graspsim._plan(scene, planner, seed, timeout, iterations, criterion, min_quality, hand, group,
                           preshape, anytime, grasp_probability, edge_resolution, min_contacts, save_search,
                           deterministic, single_hand_force_closure, min_contacts_per_hand, grasps, reachability,
                           grasp_count, ik_probability, approach, min_lift_margin)


def _plan_stats(self):
    """The planner's figures, as the plan file's "stats" (times in s, counts)."""
    return _json.loads(self.to_json())["stats"]


Plan.stats = property(_plan_stats)


def quality(contacts, mu=0.5, sides=8, com=None, length=None, object=None):
    """Grasp wrench space quality of a contact set, as ``graspsim quality --json`` reports it.

    contacts: a :class:`Contacts` (e.g. ``plan.grasp.contacts``), an N x 6 array (point, outward
    normal), a pair (points, normals) of N x 3 arrays, or a list of {"p": [x, y, z], "n": [x, y, z]}
    dicts (optionally "t", the friction pyramid's azimuth reference) as in the command's file.
    object: a mesh file for ε′ and ϱ = ε / ε′. Returns a dict: force_closure, epsilon, volume, ...
    """
    tangents = None
    if isinstance(contacts, Contacts):
        points, normals = contacts.points, contacts.normals
    elif isinstance(contacts, (list, tuple)) and contacts and isinstance(contacts[0], dict):
        try:
            points = _np.array([c["p"] for c in contacts], dtype=float)
            normals = _np.array([c["n"] for c in contacts], dtype=float)
            if any("t" in c for c in contacts):
                tangents = _np.array([c.get("t", [0.0, 0.0, 0.0]) for c in contacts], dtype=float)
        except (KeyError, TypeError, ValueError) as e:
            raise Error(f"contacts: expected {{'p': [x, y, z], 'n': [x, y, z]}} entries ({e})") from None
    elif isinstance(contacts, tuple) and len(contacts) == 2:
        points, normals = (_np.asarray(a, dtype=float) for a in contacts)
    else:
        a = _np.asarray(contacts, dtype=float)
        if a.ndim != 2 or a.shape[1] != 6:
            raise Error("contacts: expected an N x 6 array (point, normal), got shape %s" % (a.shape,))
        points, normals = a[:, :3], a[:, 3:]
    points, normals = (_np.asarray(a, dtype=float) if _np.size(a) else _np.zeros((0, 3)) for a in (points, normals))
    return _json.loads(_graspsim._quality(points, normals, tangents, mu, sides, com, length, object or "", "contacts"))
