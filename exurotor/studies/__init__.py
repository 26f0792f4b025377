"""The studies run by ``exurotor reproduce``.

Each study module listed in :data:`STUDIES` has ``NAME``, ``TITLE``, ``Run(outDir, quick)`` (writes
its figures, returns a :class:`~exurotor.studies.base.StudyResult`) and ``ValidationCases(quick)``.
The other modules of the package are not studies: ``base`` (StudyResult, ValidationCase),
``blower_matrix`` (the blower study's matrix-path steps), ``centrifuge_mbs`` (the centrifuge's
Exudyn model) and ``suites/`` (validation rows found by ``exurotor validate``).
"""

#: study name -> module path, in report order
STUDIES = {
    "validation": "exurotor.studies.validation",
    "blower_mrf": "exurotor.studies.blower_mrf",
    "centrifuge": "exurotor.studies.centrifuge",
    "gas_bearing": "exurotor.studies.gas_bearing",
    "gas_bearing_rig": "exurotor.studies.gas_bearing_rig",
    "gas_bearing_transient": "exurotor.studies.gas_bearing_transient",
}

__all__ = ["STUDIES", "AvailableStudies"]


def AvailableStudies():
    """Names of the studies whose modules are present in this installation, in report order."""
    import importlib.util
    return [n for n, mod in STUDIES.items() if importlib.util.find_spec(mod) is not None]
