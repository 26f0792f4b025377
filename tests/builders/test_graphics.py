"""Graphics attached by default: deflected tube geometry, rigid-body cylinder from the inertias,
show/color switches; one slow test renders a frame under Xvfb (skipped without it)."""

import math
import os
import shutil
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import exudyn as exu

from exurotor.builders.flexible import CreateFlexibleRotor
from exurotor.builders.graphics import DISC_COLOR, SetDeflectionScale
from exurotor.builders.rigid import CreateRigidRotor
from exurotor.errors import InputError
from exurotor.model.components import LinearBearing
from exurotor.model.modelio import LoadRotorModel
from exurotor.model.rigidrotor import RigidRotorModel
from exurotor.modelfiles import ModelFile


def Points(g):
    return np.asarray(g["points"], dtype=float).reshape(-1, 3)


def test_fe_shaft_is_a_tube_through_the_scaled_deflected_stations():
    rm = LoadRotorModel(ModelFile("fe17_benchmark.toml"))
    q0 = np.zeros(rm.ndof)
    q0[rm.lateralDofs[5, 0]] = 1e-3     # node 5 displaced 1 mm in x
    q0[rm.lateralDofs[5, 1]] = -2e-3
    mbs = exu.SystemContainer().AddSystem()
    rotor = CreateFlexibleRotor(mbs, rm, speed=100.0, initialDisplacement=q0)
    mbs.Assemble()
    ob = mbs.GetObject(rotor.object)
    assert ob["Vshow"] and ob["VgraphicsDataUserFunction"] != 0
    UF = rotor.state["graphics"]["function"]
    for scale in (1.0, 50.0):
        SetDeflectionScale(rotor, scale)
        gl = UF(mbs, rotor.object)
        assert len(gl) == rm.nElements + len(rm.discs) + len(rm.bearings)
        # element 4 joins node 4 (at rest) and node 5: its tube centre is half the scaled offset
        c = Points(gl[4]).mean(axis=0)
        np.testing.assert_allclose(c[:2], [0.5e-3 * scale, -1e-3 * scale], atol=1e-12)
        assert abs(c[2] - 0.5 * (rm.nodePositions[4] + rm.nodePositions[5])) < 1e-12
        # tube radius = half the element's outer diameter
        r = np.hypot(*(Points(gl[0])[:, :2] - Points(gl[0])[:, :2].mean(axis=0)).T).max()
        assert abs(r - 0.5 * rm.shaft[0].outerDiameter) < 1e-9
    disc = gl[rm.nElements]
    assert np.allclose(np.asarray(disc["colors"]).reshape(-1, 4)[0], DISC_COLOR)


def test_rigid_body_graphics_from_the_inertias_and_show_color_switches():
    m, Jp, Jd = 10.0, 0.05, 0.05
    b = [LinearBearing(axialPosition=z, kxx=1e6, kyy=1e6) for z in (-0.2, 0.2)]
    mbs = exu.SystemContainer().AddSystem()
    rotor = CreateRigidRotor(mbs, RigidRotorModel(m, Jp, Jd, b), color=[0.1, 0.2, 0.3, 1.0])
    ob = mbs.GetObject(rotor.body, addGraphicsData=True)
    assert ob["Vshow"]
    body = ob["VgraphicsData"][0]    # Exudyn merges the shaft and disc cylinders into one list
    pts = Points(body)
    # solid cylinder of the same m, Jp, Jd: r = sqrt(2 Jp / m), h = sqrt(12 Jd / m - 3 r^2);
    # Exudyn stores graphics points in single precision (1e-7 relative)
    r = math.sqrt(2 * Jp / m)
    rad = np.hypot(pts[:, 0], pts[:, 1])
    assert abs(rad.max() - r) < 1e-6 * r
    assert abs(np.ptp(pts[rad > 0.99 * r, 2]) - math.sqrt(12 * Jd / m - 3 * r * r)) < 1e-6
    assert abs(np.ptp(pts[:, 2]) - 0.4) < 1e-6    # the shaft spans the bearings
    assert np.allclose(np.asarray(body["colors"]).reshape(-1, 4)[0], [0.1, 0.2, 0.3, 1.0])
    ground = mbs.GetObject(rotor.ground, addGraphicsData=True)["VgraphicsData"]
    zBlocks = np.unique(np.round(np.concatenate([Points(g)[:, 2] for g in ground]), 9))
    assert zBlocks.min() < -0.2 < zBlocks.max() and zBlocks.min() < 0.2 < zBlocks.max()
    hidden = CreateRigidRotor(mbs, RigidRotorModel(m, Jp, Jd, b), show=False)
    assert not mbs.GetObject(hidden.body)["Vshow"]
    with pytest.raises(InputError, match="color"):
        CreateRigidRotor(mbs, RigidRotorModel(m, Jp, Jd, b), color=[2.0, 0.0, 0.0])


RENDER_SCRIPT = textwrap.dedent("""
    import os, sys
    import numpy as np
    import exudyn as exu
    from exurotor.builders.flexible import CreateFlexibleRotor
    from exurotor.model.modelio import LoadRotorModel
    from exurotor.modelfiles import ModelFile
    rm = LoadRotorModel(ModelFile("fe17_benchmark.toml"))
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    CreateFlexibleRotor(mbs, rm, speed=100.0)
    mbs.Assemble()
    SC.visualizationSettings.exportImages.saveImageFileName = os.path.join(sys.argv[1], "frame")
    SC.visualizationSettings.exportImages.saveImageFormat = "PNG"
    assert SC.renderer.Start()
    SC.renderer.DoIdleTasks(waitSeconds=0.3)
    SC.renderer.RedrawAndSaveImage()
    SC.renderer.Stop()
""")


@pytest.mark.slow
def test_a_frame_renders_under_xvfb(tmp_path):
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        pytest.skip("Xvfb is not installed")
    display = f":{90 + os.getpid() % 9}"
    server = subprocess.Popen([xvfb, display, "-screen", "0", "800x600x24"], stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)
    try:
        time.sleep(1.0)
        if server.poll() is not None:
            pytest.skip("Xvfb did not start")
        env = dict(os.environ, DISPLAY=display)
        for key in ("EXUDYN_SUPPRESS_UI_WINDOW_OPEN", "EXUDYN_OUTPUTDIRECTORY"):
            env.pop(key, None)
        script = tmp_path / "render.py"
        script.write_text(RENDER_SCRIPT)
        r = subprocess.run([sys.executable, str(script), str(tmp_path)], env=env, capture_output=True,
                           text=True, timeout=120)
        if r.returncode != 0 and "GLX" in (r.stderr + r.stdout):
            pytest.skip("no OpenGL on the virtual display")
        assert r.returncode == 0, r.stderr[-2000:]
        frames = sorted(tmp_path.glob("frame*.png"))
        assert frames, "no image written"
        import matplotlib.image as mpimg
        img = mpimg.imread(frames[0])[..., :3]
        # the (lit) blue disc is on the picture, not a blank frame: blue well above red
        assert np.mean(img[..., 2] - img[..., 0] > 0.3) > 0.01
    finally:
        server.terminate()
        server.wait(timeout=10)
