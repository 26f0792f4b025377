"""Write the ROSS-saved rotor files of tests/model/data and ROSS's own lateral modes of them.

Run with ROSS installed (it is never a dependency of exurotor; it needs Python >= 3.13)::

    python3.13 -m venv /tmp/ross && /tmp/ross/bin/pip install ross-rotordynamics
    /tmp/ross/bin/python tests/model/data/make_ross_fixtures.py

It writes ``ross_compressor.toml`` (saved by ``ross.Rotor.save``), ``ross_rotor_no_pedestal.toml``
(the same rotor with both journal bearings to ground, for the conversion test) and
``ross_compressor_modes.json``: ROSS's damped natural frequencies (rad/s) and log decrements of
the lowest lateral modes at two speeds that are points of the bearing and seal speed tables (so
that interpolation of the tables plays no part), from ``Rotor.run_modal(speed, num_modes=24,
sparse=False)`` on the 4-DOF (lateral) conversion of the rotor.
"""

import json
from pathlib import Path

import numpy as np
import ross as rs
from ross.rotor_assembly import convert_6dof_to_4dof

HERE = Path(__file__).parent
SPEEDS = np.array([0.0, 200.0, 400.0, 600.0, 800.0, 1000.0, 1200.0])   # rad/s
MODAL_SPEEDS = (400.0, 1000.0)                                        # rad/s, table points


def CompressorLikeRotor(pedestal=True):
    steel = rs.Material(name="steel_4140", rho=7850.0, E=205e9, G_s=80e9)
    # a layer that only adds mass and rotary inertia (an impeller hub modelled as shaft)
    hub = rs.Material(name="hub_mass_only", rho=7850.0, E=6894.75, G_s=6894.75)
    sleeve = rs.Material(name="sleeve", rho=7800.0, E=200e9, G_s=77e9)
    # stepped shaft: (length, odl, odr)
    spans = [(0.06, 0.075, 0.075), (0.06, 0.075, 0.09), (0.05, 0.09, 0.09), (0.05, 0.09, 0.09),
             (0.07, 0.10, 0.10), (0.07, 0.10, 0.10), (0.08, 0.11, 0.11), (0.08, 0.11, 0.11),
             (0.08, 0.11, 0.11), (0.08, 0.11, 0.11), (0.08, 0.11, 0.11), (0.08, 0.11, 0.11),
             (0.08, 0.11, 0.11), (0.08, 0.11, 0.11), (0.07, 0.10, 0.10), (0.07, 0.10, 0.10),
             (0.05, 0.09, 0.09), (0.05, 0.09, 0.09), (0.06, 0.09, 0.075), (0.06, 0.075, 0.075)]
    shaft = []
    for n, (L, odl, odr) in enumerate(spans):
        shaft.append(rs.ShaftElement(L=L, idl=0.0, odl=odl, idr=0.0, odr=odr, material=steel, n=n,
                                     shear_effects=True, rotary_inertia=True, gyroscopic=True))
    for n in (7, 9, 11):          # impeller hubs: mass-only layers over the impeller spans
        shaft.append(rs.ShaftElement(L=0.08, idl=0.11, odl=0.16, material=hub, n=n))
    shaft.append(rs.ShaftElement(L=0.07, idl=0.10, odl=0.125, material=sleeve, n=4))  # sleeve
    disks = [rs.DiskElement(n=8, m=22.0, Id=0.12, Ip=0.21),
             rs.DiskElement(n=10, m=21.0, Id=0.115, Ip=0.20),
             rs.DiskElement(n=12, m=20.0, Id=0.11, Ip=0.19),
             rs.DiskElement(n=20, m=8.0, Id=0.02, Ip=0.03)]         # coupling hub
    kb = np.array([2.0e8, 2.3e8, 2.6e8, 2.9e8, 3.2e8, 3.4e8, 3.6e8])
    cb = np.array([2.6e5, 2.4e5, 2.2e5, 2.0e5, 1.9e5, 1.8e5, 1.7e5])
    kxy = np.array([0.0, 2.0e7, 4.0e7, 6.0e7, 8.0e7, 1.0e8, 1.2e8])
    bearings = [
        rs.BearingElement(n=2, kxx=kb, kyy=1.1 * kb, kxy=kxy, kyx=-kxy, cxx=cb, cyy=1.05 * cb,
                          cxy=0.02 * cb, cyx=-0.02 * cb, kzz=5e8, czz=1e4, speed=SPEEDS,
                          tag="Journal bearing DE"),
        # non-drive-end bearing sits on a pedestal (point mass on springs)
        rs.BearingElement(n=17, kxx=0.9 * kb, kyy=kb, kxy=0.8 * kxy, kyx=-0.8 * kxy, cxx=cb,
                          cyy=cb, speed=SPEEDS, n_link=21 if pedestal else None,
                          tag="Journal bearing NDE"),
    ]
    if pedestal:
        bearings.append(rs.BearingElement(n=21, kxx=4e8, kyy=5e8, cxx=2e4, cyy=2e4, tag="Pedestal NDE"))
    ks = np.array([1.0e6, 1.5e6, 2.5e6, 4.0e6, 6.0e6, 8.5e6, 1.1e7])
    kc = np.array([0.0, 4.0e5, 1.0e6, 1.8e6, 2.8e6, 4.0e6, 5.4e6])
    cs = np.array([3.0e3, 3.0e3, 3.1e3, 3.2e3, 3.3e3, 3.4e3, 3.5e3])
    seals = [rs.SealElement(n=6, kxx=ks, kyy=ks, kxy=kc, kyx=-kc, cxx=cs, cyy=cs, speed=SPEEDS,
                            tag="Balance piston seal"),
             rs.SealElement(n=14, kxx=0.5 * ks, kyy=0.5 * ks, kxy=0.5 * kc, kyx=-0.5 * kc,
                            cxx=0.5 * cs, cyy=0.5 * cs, speed=SPEEDS, tag="Eye seal")]
    masses = [rs.PointMass(n=21, m=35.0, tag="Pedestal mass")] if pedestal else []
    return rs.Rotor(shaft, disks, bearings + seals, point_mass_elements=masses)


def LateralModes(rotor, speed, nModes=10):
    r4 = convert_6dof_to_4dof(rotor)
    modal = r4.run_modal(speed=speed, num_modes=2 * nModes + 4, sparse=False)
    keep = np.argsort(modal.wd)[: nModes]
    wd = modal.wd[keep]
    return {"speed_rad_s": speed, "dampedFrequencies_rad_s": wd.tolist(),
            "naturalFrequencies_rad_s": modal.wn[keep].tolist(),
            "logDecrements": modal.log_dec[keep].tolist()}


def main():
    for name, pedestal in (("ross_rotor_no_pedestal.toml", False), ("ross_compressor.toml", True)):
        path = HERE / name
        if path.exists():
            path.unlink()          # Rotor.save adds to an existing file
        CompressorLikeRotor(pedestal).save(path)
    modes = {"ross_version": rs.__version__, "file": path.name,
             "method": "ross Rotor.run_modal(speed, num_modes=24, sparse=False) on "
                       "convert_6dof_to_4dof(Rotor.load(file)); lowest modes by damped frequency",
             "modes": [LateralModes(rs.Rotor.load(path), s) for s in MODAL_SPEEDS]}
    (HERE / "ross_compressor_modes.json").write_text(json.dumps(modes, indent=1) + "\n")
    print(json.dumps(modes, indent=1))


if __name__ == "__main__":
    main()
