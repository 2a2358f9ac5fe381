"""cmake --install puts a working package into the prefix's Python path (RPATH to the installed
libraries, no reference back to the build tree)."""

import os
import subprocess
import sys

import pytest

from conftest import REFERENCE_CAN

BUILD = os.environ.get("GRASPSIM_BUILD_DIR")
PYDIR = os.environ.get("GRASPSIM_PYTHON_INSTALL_DIR")
CMAKE = os.environ.get("GRASPSIM_CMAKE", "cmake")


@pytest.mark.skipif(not BUILD or not PYDIR, reason="run by ctest, which names the build and install directories")
def test_installed_package_plans(tmp_path):
    prefix = tmp_path / "prefix"
    r = subprocess.run([CMAKE, "--install", BUILD, "--prefix", str(prefix)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    site = prefix / PYDIR
    assert (site / "graspsim" / "__init__.py").exists()
    script = (
        "import graspsim, sys\n"
        f"assert graspsim.__file__.startswith({str(site)!r}), graspsim.__file__\n"
        f"p = graspsim.plan(graspsim.Scene.load({REFERENCE_CAN!r}), seed=1, iterations=3000, timeout=0)\n"
        "print(p.status)\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == 0 and r.stdout.strip() == "success", r.stdout + r.stderr
