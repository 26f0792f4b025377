"""Control inputs: values computed once per step (zero-order hold) in one chained pre-step function.

A control value lives in ``mbs.variables[name]`` (read by Python user functions) and, once a
symbolic law asks for it, in a named ``exudyn.symbolic.Real`` set at the same time (read by
recorded user functions). Builders that need per-step work of their own (e.g. the symbolic spin
speed of a free rigid rotor) append a task to the same pre-step function (:func:`PreStepTasks`).
"""

import math

from ..checks import CheckFinite
from ..errors import InputError

__all__ = ["AddControlInput", "ControlSymbol", "PreStepTasks", "SetPreStepUserFunction", "CheckPreStep"]

PRE_STEP_KEY = "exurotor.preStep"
PRE_STEP_FUNCTION_KEY = "exurotor.preStepFunction"
PRE_STEP_CHAINED_KEY = "exurotor.preStepChained"
SYMBOLIC_CONTROLS_KEY = "exurotor.symbolicControls"


def PreStepTasks(mbs):
    """The list of tasks ``task(mbs, t)`` run by exurotor's pre-step user function (installed once).

    A pre-step user function set before the first call is chained after the tasks. One set later
    with ``mbs.SetPreStepUserFunction`` replaces exurotor's (:func:`CheckPreStep` raises then); chain
    it with :func:`SetPreStepUserFunction` instead.
    """
    if PRE_STEP_KEY in mbs.variables:
        return mbs.variables[PRE_STEP_KEY]
    tasks = []
    mbs.variables[PRE_STEP_KEY] = tasks
    previous = _PythonFunction(mbs.GetPreStepUserFunction())
    chained = [previous]
    mbs.variables[PRE_STEP_CHAINED_KEY] = chained

    def UFpreStep(mbs, t):
        for task in tasks:
            task(mbs, t)
        if chained[0] is not None:
            return chained[0](mbs, t)
        return True

    mbs.SetPreStepUserFunction(UFpreStep)
    mbs.variables[PRE_STEP_FUNCTION_KEY] = UFpreStep
    return tasks


def _PythonFunction(uf):
    """The Python callable of what ``mbs.GetPreStepUserFunction()`` returns (1.13: a dict
    {'function': f, 'type': 'Python'}; 0 when none is set)."""
    if isinstance(uf, dict):
        uf = uf.get("function")
    return uf if callable(uf) else None


def SetPreStepUserFunction(mbs, function):
    """Set the user's own pre-step function *after* exurotor's tasks (control inputs, speed updates).

    Use this instead of ``mbs.SetPreStepUserFunction``, which would replace exurotor's pre-step
    function. Without exurotor tasks it is ``mbs.SetPreStepUserFunction`` itself.

    Args:
        mbs: the MainSystem.
        function: ``(mbs, t) -> bool`` (return False to stop the simulation), or None to remove it.

    Example:
        >>> import exudyn as exu
        >>> mbs = exu.SystemContainer().AddSystem()
        >>> AddControlInput(mbs, "u", lambda mbs, t: 1.0)
        >>> SetPreStepUserFunction(mbs, lambda mbs, t: True)
        >>> CheckPreStep(mbs)
    """
    if function is not None and not callable(function):
        from ..errors import InputError
        raise InputError(f"SetPreStepUserFunction: function = {function!r}: must be callable (mbs, t) -> bool")
    if PRE_STEP_KEY not in mbs.variables:
        mbs.SetPreStepUserFunction(function if function is not None else 0)
        return
    mbs.variables[PRE_STEP_CHAINED_KEY][0] = function
    mbs.SetPreStepUserFunction(mbs.variables[PRE_STEP_FUNCTION_KEY])


def CheckPreStep(mbs):
    """Raise InputError if exurotor's pre-step function (with tasks) was replaced by another one.

    Called by :func:`~exurotor.builders.simulate.SimulateTime`; the control inputs would stay at
    their initial values (e.g. an MRF current of 0) without it.
    """
    tasks = mbs.variables.get(PRE_STEP_KEY)
    if not tasks:
        return
    current = _PythonFunction(mbs.GetPreStepUserFunction())
    if current is not mbs.variables.get(PRE_STEP_FUNCTION_KEY):
        from ..errors import InputError
        name = getattr(current, "__name__", repr(current))
        raise InputError(f"CheckPreStep: the pre-step user function is {name}, which replaced exurotor's "
                         f"(it computes {len(tasks)} control input/speed update task(s), which would stay at "
                         "their initial values); set your function with "
                         "exurotor.builders.controls.SetPreStepUserFunction(mbs, f) to chain it after them")


def _SymbolicControls(mbs):
    return mbs.variables.setdefault(SYMBOLIC_CONTROLS_KEY, {})


def ControlSymbol(mbs, name):
    """Named symbolic variable that follows the control input ``name`` (created on first use).

    Example:
        >>> import exudyn as exu
        >>> mbs = exu.SystemContainer().AddSystem()
        >>> ControlSymbol(mbs, "u").Evaluate()
        0.0
    """
    from .symbolic import SymbolicVariable
    reg = _SymbolicControls(mbs)
    if name not in reg:
        reg[name] = SymbolicVariable(mbs, name, mbs.variables.get(name, 0.0))
    return reg[name]


def AddControlInput(mbs, name, function, samplePeriod=0.0, initialValue=0.0):
    """Compute a control value once per step (zero-order hold) into ``mbs.variables[name]``.

    ``function(mbs, t) -> float`` is called in the pre-step user function (``t`` is the end of the
    coming step; the state is that of the step start). Station laws with ``usesControl`` read the
    value (Python user functions from ``mbs.variables``, symbolic ones through a named symbolic
    variable that is set at the same time). Several inputs can be added; an existing pre-step user
    function set before the first call is chained (one set *after* it replaces exurotor's).

    Args:
        mbs: the MainSystem.
        name: key of the value in ``mbs.variables`` (str).
        function: callable (mbs, t) -> float.
        samplePeriod: hold the value for this time (s); 0 updates every step.
        initialValue: value before the first step.

    Example:
        >>> import exudyn as exu
        >>> mbs = exu.SystemContainer().AddSystem()
        >>> AddControlInput(mbs, "u", lambda mbs, t: 0.5 if t > 0.1 else 0.0)
        >>> mbs.variables["u"]
        0.0
    """
    if not isinstance(name, str) or not name:
        raise InputError(f"AddControlInput: name = {name!r}: must be a non-empty str")
    if not callable(function):
        raise InputError(f"AddControlInput: function = {function!r}: must be callable (mbs, t) -> float")
    period = CheckFinite("samplePeriod", samplePeriod, where="AddControlInput")
    if period < 0.0:
        raise InputError(f"AddControlInput: samplePeriod = {samplePeriod!r}: allowed range [0, inf)")
    mbs.variables[name] = CheckFinite("initialValue", initialValue, where="AddControlInput")
    symbols = _SymbolicControls(mbs)
    if name in symbols:
        symbols[name].SetValue(mbs.variables[name])
    state = {"next": -math.inf}

    def Task(mbs, t):
        if period > 0.0 and t < state["next"]:
            return
        # the small margin keeps a sample period that is a multiple of the step from slipping a step
        state["next"] = t + period - 1e-12 * max(1.0, abs(t))
        value = float(function(mbs, t))
        mbs.variables[name] = value
        sym = symbols.get(name)
        if sym is not None:
            sym.SetValue(value)

    PreStepTasks(mbs).append(Task)
