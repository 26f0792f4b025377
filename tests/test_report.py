"""The report an engineer signs: papers by authors, no internal labels or outside paths, provenance
with units (dimensionless said so)."""

from exurotor.report import PAPERS, ProvenanceTableMarkdown, PublicText


def test_public_text_names_papers_and_drops_outside_paths():
    t = PublicText("Centrifuge (seed 001): the seed's Table 2; source shared/seeds/002_31eca613e1dbfd71.txt; "
                   "prototype /work/tmp/x.py; diskHeight = 0.46 TEXT; value from the paper (TEXT); seed Fig. 1")
    assert "seed" not in t.lower() and "TEXT" not in t and "/work" not in t
    assert f"({PAPERS['001']})" in t and PAPERS["002"] in t and "the paper's Table 2" in t
    assert "paper Fig. 1" in t
    # a random-number seed is not a paper
    assert PublicText("Monte Carlo with seed = 3") == "Monte Carlo with seed = 3"


def test_provenance_table_has_units_and_references():
    rows = [{"quantity": "bearing[0].kxx", "value": 2.0e6, "unit": "N/m", "source": "paper",
             "reference": "seed 000, Sec. 2", "note": "as printed"},
            {"quantity": "mu1", "value": 0.01, "unit": "-", "source": "reconstructed", "note": "seed: not given"}]
    md = ProvenanceTableMarkdown(rows)
    lines = md.splitlines()
    assert lines[0] == "| quantity | value | unit | source | reference | note |"
    assert lines[2] == f"| bearing[0].kxx | 2e+06 | N/m | paper | {PAPERS['000']}, Sec. 2 | as printed |"
    assert lines[3] == "| mu1 | 0.01 | dimensionless | reconstructed |  | paper: not given |"
    text = ProvenanceTableMarkdown([{"quantity": "form", "value": "perAxis", "unit": "-", "source": "defined"}])
    assert text.splitlines()[2] == "| form | perAxis | - | defined |  |  |"
