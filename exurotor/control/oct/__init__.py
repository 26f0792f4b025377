"""Semi-active optimal control (Pontryagin) of the forced SDOF oscillator, one job per module.

``model`` (problem, closed forms, control law), ``pieces`` (exact piecewise-constant evaluation and
the direct method's optimiser step), ``flow`` (exact bang-bang flow and the damped Newton of the
shooting methods), ``periodic``, ``finite``, ``baseline``, ``dimensional``. Import each name from the module that
defines it (e.g. ``from exurotor.control.oct.periodic import PeriodicOCT``).
"""
