"""The layer contract of docs/architecture.md, enforced on the source (AST, nothing is imported).

The table under "## Layers" in docs/architecture.md is the specification: each row names a layer,
its modules, the layers it may import and the restricted third-party packages it may import. The
test fails when a module (also in a function-level import) imports a layer it may not, when a module
outside the table appears, when exudyn or matplotlib is imported outside its layer, and when a
module imports a private name (``from .x import _Name``) of another module.
"""

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "exurotor"
#: third-party packages only some layers may import (column 4 of the table)
RESTRICTED = ("exudyn", "matplotlib")


def _Cells(line):
    return [c.strip() for c in line.strip().strip("|").split("|")]


def LayerTable():
    """{layer: (modules, allowed layers, allowed restricted packages)} from docs/architecture.md."""
    text = (ROOT / "docs" / "architecture.md").read_text()
    section = text.split("\n## Layers", 1)[1].split("\n## ", 1)[0]
    rows = [_Cells(ln) for ln in section.splitlines() if ln.startswith("| ")]
    assert rows and rows[0][:4] == ["layer", "modules", "may import", "may import (third party)"], rows[:1]
    table = {}
    for layer, modules, allowed, third in rows[1:]:
        names = lambda cell: {n for n in re.findall(r"`([^`]+)`", cell)} | (
            {w.strip() for w in re.sub(r"`[^`]+`", "", cell).split(",") if w.strip() not in ("", "-", "–")})
        table[layer] = (set(re.findall(r"`([^`]+)`", modules)), names(allowed), names(third))
    return table


def _ModuleName(path):
    rel = path.relative_to(ROOT).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _Modules():
    return sorted(p for p in PACKAGE.rglob("*.py") if "_models" not in p.parts)


def _LayerOf(module, table):
    """Layer of a dotted module name: a subpackage row ('model/') or a top-level module row ('io')."""
    parts = module.split(".")
    keys = [parts[1] + "/"] if len(parts) > 2 or (len(parts) == 2 and (PACKAGE / parts[1]).is_dir()) else []
    keys.append(parts[1] if len(parts) > 1 else "exurotor")
    for layer, (mods, _, _) in table.items():
        if any(k in mods for k in keys):
            return layer
    return None


def _Imports(path):
    """(target module, imported names, line) of every import in the file, relative ones resolved."""
    module = _ModuleName(path)
    package = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield a.name, [], node.lineno
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[:len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            names = [a.name for a in node.names]
            if not node.module and node.level:   # from . import x: x may be a module
                for n in names:
                    if (PACKAGE.parent / (target.replace(".", "/") + "/" + n)).exists() or \
                            (PACKAGE.parent / (target.replace(".", "/") + "/" + n + ".py")).exists():
                        yield f"{target}.{n}", [], node.lineno
                        names = [m for m in names if m != n]
            if names:
                yield target, names, node.lineno


def test_the_table_covers_every_module():
    table = LayerTable()
    missing = [_ModuleName(p) for p in _Modules() if _LayerOf(_ModuleName(p), table) is None]
    assert not missing, f"modules without a layer in docs/architecture.md: {missing}"


def _Violations():
    table = LayerTable()
    out = []
    for path in _Modules():
        module = _ModuleName(path)
        layer = _LayerOf(module, table)
        _, allowed, third = table[layer]
        for target, names, line in _Imports(path):
            where = f"{path.relative_to(ROOT)}:{line}"
            top = target.split(".")[0]
            if top in RESTRICTED and top not in third:
                out.append(f"{where}: layer {layer!r} imports {top}")
            if top != "exurotor":
                continue
            other = _LayerOf(target, table)
            if other != layer and other not in allowed:
                out.append(f"{where}: layer {layer!r} imports {target} (layer {other!r})")
            private = [n for n in names if n.startswith("_") and not n.startswith("__")]
            if private and target != module:
                out.append(f"{where}: private name(s) {private} imported from {target}")
    return out


def test_no_module_breaks_the_layer_contract():
    bad = _Violations()
    assert not bad, "layer contract broken:\n" + "\n".join(bad)


@pytest.mark.parametrize("source, expected", [
    ("from ..builders.system import NewSystem\n", "layer 'analysis' imports exurotor.builders.system"),
    ("import exudyn\n", "layer 'analysis' imports exudyn"),
    ("from .speedgrid import _Hidden\n", "private name(s) ['_Hidden']"),
])
def test_the_checker_catches_a_violation(monkeypatch, source, expected):
    # a module planted in the analysis layer must be reported (the test can fail)
    planted = PACKAGE / "analysis" / "_layer_probe.py"
    monkeypatch.setitem(globals(), "_Modules", lambda: [planted])
    real = Path.read_text
    monkeypatch.setattr(Path, "read_text", lambda self, *a, **k: source if self == planted else real(self, *a, **k))
    assert any(expected in v for v in _Violations())
