"""render() returns the pixels `graspsim render` writes into its PNG."""

import numpy as np

import graspsim
from conftest import REFERENCE_CAN, cli


def test_render_equals_the_cli_png(can, cli_can_plan, tmp_path):
    plan = graspsim.Plan.load(str(cli_can_plan))
    png = tmp_path / "cli.png"
    r = cli("render", REFERENCE_CAN, "--plan", cli_can_plan, "--overlay", "tree,path,cones", "--camera", "side",
            "--width", "320", "--height", "240", "--out", png)
    assert r.returncode == 0, r.stderr
    img = graspsim.render(can, plan, overlays=["tree", "path", "cones"], camera="side", width=320, height=240)
    assert img.shape == (240, 320, 3) and img.dtype == np.uint8
    ref = graspsim.read_png(str(png))
    assert ref.shape == (240, 320, 4) and (ref[:, :, 3] == 255).all()
    np.testing.assert_array_equal(img, ref[:, :, :3])
    # Not a blank picture: the start state without the plan differs from the grasp with overlays.
    start = graspsim.render(can, camera="side", width=320, height=240)
    assert (start != img).any(axis=2).mean() > 0.001
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 50
