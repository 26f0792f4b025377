"""mbs.CreateFlexibleRotor / mbs.CreateRigidRotor bound on Exudyn's MainSystem like mbs.CreateRigidBody."""

import subprocess
import sys

import numpy as np

import exudyn as exu

import exurotor.builders  # noqa: F401  (binds the MainSystem methods)
from exurotor.builders.eigen import ExudynEigenvalues
from exurotor.builders.flexible import CreateFlexibleRotor, FlexibleRotorItems
from exurotor.builders.rigid import RigidRotorItems
from exurotor.model.components import LinearBearing
from exurotor.model.rigidrotor import RigidRotorModel


def Model():
    b = [LinearBearing(axialPosition=z, kxx=1e6, kyy=1.5e6) for z in (-0.2, 0.2)]
    return RigidRotorModel(10.0, 0.05, 0.025, b)


def test_methods_return_the_builders_items_with_the_same_model():
    mbs = exu.SystemContainer().AddSystem()
    fe = mbs.CreateFlexibleRotor(Model(), speed=200.0)
    rigid = mbs.CreateRigidRotor(Model(), speed=200.0)
    assert isinstance(fe, FlexibleRotorItems) and isinstance(rigid, RigidRotorItems)
    mbs.Assemble()
    ref = exu.SystemContainer().AddSystem()
    CreateFlexibleRotor(ref, Model(), speed=200.0)
    ref.Assemble()
    # both rotors (the method-built FE one and the rigid one) carry the same 4 whirl modes as the
    # free function's rotor (Exudyn's Rxyz rigid body and the 4-DOF matrices agree to ~1e-12)
    lam, lamRef = ExudynEigenvalues(mbs), ExudynEigenvalues(ref)
    np.testing.assert_allclose(np.sort(lam.imag), np.sort(np.repeat(lamRef.imag, 2)), rtol=1e-9)


def test_importing_the_builders_binds_the_methods():
    code = ("import exudyn as exu, exurotor.builders; mbs = exu.SystemContainer().AddSystem(); "
            "print(callable(mbs.CreateFlexibleRotor), callable(mbs.CreateRigidRotor), "
            "exu.MainSystem.CreateRigidRotor.__module__)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    # (the last line: Exudyn may print notes first)
    assert out.stdout.strip().splitlines()[-1].split() == ["True", "True", "exurotor.builders.mbsextensions"]
