"""The studies run by ``exurotor reproduce``; each module has NAME, TITLE and Run(outDir, quick)."""

#: study name -> module path, in report order
STUDIES = {
    "validation": "exurotor.studies.validation",
    "blower_mrf": "exurotor.studies.blower_mrf",
    "centrifuge": "exurotor.studies.centrifuge",
    "gas_bearing": "exurotor.studies.gas_bearing",
    "gas_bearing_rig": "exurotor.studies.gas_bearing_rig",
}

__all__ = ["STUDIES", "AvailableStudies"]


def AvailableStudies():
    """Names of the studies whose modules are present in this installation, in report order."""
    import importlib.util
    return [n for n, mod in STUDIES.items() if importlib.util.find_spec(mod) is not None]
