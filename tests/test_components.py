"""Component discovery through the ``exurotor.components`` entry-point group, with small
distributions made in a temporary folder (importlib.metadata finds ``*.dist-info`` on sys.path)."""

import importlib
import textwrap

import numpy as np
import pytest

from exurotor.components import (AvailableComponents, ComponentEntryPoints, ComponentError,
                                 DescribeComponents, LoadComponent)
from exurotor.errors import InputError

LAW = '''
from exurotor.laws.base import LateralLaw

class IsoSpringDamper(LateralLaw):
    """Isotropic spring-damper F = -k q - c q'."""
    def __init__(self, stiffness, damping):
        self.stiffness, self.damping = stiffness, damping

    def Force(self, x, y, vx, vy, speed=0.0, u=0.0, ops=None):
        return (-self.stiffness * x - self.damping * vx, -self.stiffness * y - self.damping * vy)
'''


def _Dist(root, name, version, entries, module=None, code=None):
    info = root / f"{name}-{version}.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: {version}\n")
    lines = "\n".join(f"{k} = {v}" for k, v in entries.items())
    (info / "entry_points.txt").write_text(f"[exurotor.components]\n{lines}\n")
    if module:
        (root / f"{module}.py").write_text(textwrap.dedent(code))


@pytest.fixture
def site(tmp_path, monkeypatch):
    monkeypatch.syspath_prepend(str(tmp_path))
    importlib.invalidate_caches()
    return tmp_path


def test_discovers_and_loads_a_component(site):
    _Dist(site, "xr_demo_law", "0.3", {"xr_iso": "xr_demo_mod:IsoSpringDamper"}, "xr_demo_mod", LAW)
    assert "xr_iso" in ComponentEntryPoints()
    desc = [d for d in DescribeComponents() if d["name"] == "xr_iso"]
    assert desc == [{"name": "xr_iso", "value": "xr_demo_mod:IsoSpringDamper", "distribution": "xr_demo_law 0.3"}]
    cls = LoadComponent("xr_iso")
    law = cls(stiffness=2e6, damping=300.0)
    K, C = law.Linearization()
    # the base class's finite differences of a linear law: exact up to round-off of the differences
    assert np.allclose(K, 2e6 * np.eye(2), rtol=1e-6, atol=1e-3)
    assert np.allclose(C, 300.0 * np.eye(2), rtol=1e-6, atol=1e-6)
    assert AvailableComponents()["xr_iso"] is cls


def test_broken_entry_point_is_reported_with_distribution_and_entry_point(site):
    _Dist(site, "xr_demo_law", "0.3", {"xr_iso": "xr_demo_mod:IsoSpringDamper"}, "xr_demo_mod", LAW)
    _Dist(site, "xr_broken_pkg", "1.2", {"xr_broken": "xr_no_such_module:Damper",
                                         "xr_noattr": "xr_demo_mod:NoSuchClass"})
    with pytest.raises(ComponentError) as e:
        LoadComponent("xr_broken")
    msg = str(e.value)
    assert "xr_broken_pkg 1.2" in msg and "'xr_broken = xr_no_such_module:Damper'" in msg
    assert "ModuleNotFoundError" in msg and e.value.distribution == "xr_broken_pkg 1.2"
    with pytest.raises(ComponentError, match="xr_noattr = xr_demo_mod:NoSuchClass.*AttributeError"):
        LoadComponent("xr_noattr")
    with pytest.raises(ComponentError, match="xr_broken_pkg 1.2"):
        AvailableComponents()
    with pytest.warns(RuntimeWarning, match="xr_broken"):
        found = AvailableComponents(strict=False)
    assert "xr_iso" in found and "xr_broken" not in found and "xr_noattr" not in found


def test_unknown_and_duplicate_names(site):
    _Dist(site, "xr_demo_law", "0.3", {"xr_iso": "xr_demo_mod:IsoSpringDamper"}, "xr_demo_mod", LAW)
    with pytest.raises(InputError, match="component 'xr_nothing': not installed .*installed: .*xr_iso"):
        LoadComponent("xr_nothing")
    _Dist(site, "xr_other_pkg", "2.0", {"xr_iso": "xr_other_mod:Iso"})
    with pytest.raises(ComponentError, match="declared twice.*xr_demo_law 0.3.*xr_other_pkg 2.0|"
                                             "declared twice.*xr_other_pkg 2.0.*xr_demo_law 0.3"):
        ComponentEntryPoints()
