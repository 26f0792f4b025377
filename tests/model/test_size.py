"""Size guard: the memory estimate and the refusal before allocation."""

import numpy as np
import pytest

from exurotor.analysis.campbell import Campbell
from exurotor.analysis.modalanalysis import ModalAnalysis
from exurotor.errors import InputError
from exurotor.model.components import LinearBearing
from exurotor.model.material import STEEL
from exurotor.model.modelio import LoadRotorModel
from exurotor.model.rotor import RotorModel
from exurotor.model.shaft import ShaftElement
from exurotor.model.size import CheckModelSize, EstimateMemory, MemoryLimit, ModelSizeError


def test_sparse_estimates_grow_linearly_dense_quadratically():
    for analysis in ("assembly", "modal", "campbell", "unbalance"):
        ratio = EstimateMemory(80_000, analysis, nSpeeds=20) / EstimateMemory(40_000, analysis, nSpeeds=20)
        assert ratio == pytest.approx(2.0, rel=1e-9)
    dense = EstimateMemory(8_000, "modal", dense=True) / EstimateMemory(4_000, "modal", dense=True)
    assert 3.5 < dense < 4.0
    # the dense state space of 8004 coordinates: (2n)^2 complex numbers several times, > 3 GB
    assert EstimateMemory(8004, "modal", nModes=None) > 3e9


def test_refusal_names_estimate_and_limit():
    with pytest.raises(ModelSizeError, match=r"40000004 coordinates: assembly needs about 120\.0 GB.*8\.0 GB") as e:
        CheckModelSize(4 * (10_000_000 + 1), limit=8e9)
    assert e.value.estimate > e.value.limit == 8e9
    assert CheckModelSize(4 * 20_001, "campbell", nSpeeds=20, limit=8e9) < 8e9


def test_memory_limit_from_environment(monkeypatch):
    monkeypatch.setenv("EXUROTOR_MEMORY_LIMIT_GB", "2.5")
    assert MemoryLimit() == 2.5e9
    monkeypatch.setenv("EXUROTOR_MEMORY_LIMIT_GB", "lots")
    with pytest.raises(Exception, match="EXUROTOR_MEMORY_LIMIT_GB"):
        MemoryLimit()


def test_rotor_model_refused_before_assembly(monkeypatch):
    monkeypatch.setenv("EXUROTOR_MEMORY_LIMIT_GB", "0.001")      # 1 MB: about 330 coordinates
    e = ShaftElement(0.001, 0.04, STEEL)
    with pytest.raises(ModelSizeError, match="RotorModel: the model has 4004 coordinates"):
        RotorModel([e] * 1000)
    RotorModel([e] * 10)                                          # small models still build


def test_model_file_with_a_huge_count_is_refused(tmp_path, monkeypatch):
    monkeypatch.setenv("EXUROTOR_MEMORY_LIMIT_GB", "8")
    p = tmp_path / "huge.toml"
    # 100 tables of the largest count a table may have: 10 million elements in all
    table = '[[shaft]]\nlength = 1e-5\nouterDiameter = 0.04\nmaterial = "steel"\ncount = 100000\n'
    p.write_text('[materials.steel]\ndensity = 7810.0\nyoungsModulus = 211e9\nshearModulus = 81.2e9\n'
                 + table * 100)
    with pytest.raises(InputError, match=r"huge\.toml: RotorModel: the model has 40000004 coordinates.*GB"):
        LoadRotorModel(p)


def test_dense_paths_refused_instead_of_array_memory_error(monkeypatch):
    shaft = [ShaftElement(0.01, 0.04, STEEL) for _ in range(100)]
    rotor = RotorModel(shaft, bearings=[LinearBearing(0, kxx=1e7, kyy=1e7),
                                        LinearBearing(100, kxx=1e7, kyy=1e7)])
    # a 20 MB limit: the dense state space of 404 coordinates (~ 40 MB) is refused, the sparse
    # paths run
    monkeypatch.setenv("EXUROTOR_MEMORY_LIMIT_GB", "0.02")
    with pytest.raises(ModelSizeError, match="dense path"):
        ModalAnalysis(rotor, 0.0)
    with pytest.raises(ModelSizeError, match="dense path"):
        Campbell(rotor, [0.0, 100.0], nModes=4, method="dense")
    res = ModalAnalysis(rotor, 0.0, nModes=4)
    cr = Campbell(rotor, [0.0, 100.0], nModes=4)
    np.testing.assert_allclose(cr.naturalFrequencies[0], res.naturalFrequencies, rtol=1e-6)
