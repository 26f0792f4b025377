"""Force laws (no exudyn import): written once, used as Python user functions, recorded as
exudyn.symbolic expressions, and linearised for eigen-analyses."""
