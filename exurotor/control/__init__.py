"""Control design on the matrix path (no exudyn): PD control of a rotor with an actuator input
matrix (:mod:`.pd`), pseudo-modal reduction of a state-space plant (:mod:`.reduction`) and the
semi-active optimal control of a forced SDOF oscillator (:mod:`.oct`). Import each name from the
module that defines it. Inside this package ``import control`` is an absolute import and gets
python-control (docs/architecture.md)."""
