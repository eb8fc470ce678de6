"""The package's imports point one way: no import cycles, and library code never reaches into the CLI."""

import ast
from pathlib import Path

PKG = Path(__file__).resolve().parents[1] / "motiongen"


def _names(root: Path) -> dict[str, Path]:
    out = {}
    for p in root.rglob("*.py"):
        rel = p.relative_to(root.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = p
    return out


MODULES = _names(PKG)


def _module_name(path: Path) -> str:  # noqa: D103
    rel = path.relative_to(PKG.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _imports(path: Path, *, top_level_only: bool) -> set[str]:
    """motiongen modules a file imports (``from a import b`` counts a.b when that is a module)."""
    tree = ast.parse(path.read_text())
    me = _module_name(path)
    package = me if path.name == "__init__.py" else me.rpartition(".")[0]
    nodes = tree.body if top_level_only else list(ast.walk(tree))
    if top_level_only:  # module level, including inside if/try blocks at module level
        stack, nodes = list(tree.body), []
        while stack:
            n = stack.pop()
            nodes.append(n)
            if isinstance(n, (ast.If, ast.Try)):
                stack.extend(n.body + n.orelse + getattr(n, "finalbody", []) + [h for x in getattr(n, "handlers", []) for h in x.body])
    out = set()
    for n in nodes:
        if isinstance(n, ast.Import):
            out |= {a.name for a in n.names if a.name.startswith("motiongen")}
        elif isinstance(n, ast.ImportFrom):
            base = n.module or ""
            if n.level:
                base = ".".join(package.split(".")[: len(package.split(".")) - n.level + 1] + ([n.module] if n.module else []))
            if base.startswith("motiongen"):
                for a in n.names:  # "from pkg import submodule" depends on the submodule, not on pkg's __init__
                    sub = f"{base}.{a.name}"
                    out.add(sub if sub in MODULES else base)
    return out


def test_no_import_cycles_at_import_time():
    graph = {m: {i for i in _imports(p, top_level_only=True) if i in MODULES and i != m} for m, p in MODULES.items()}
    state: dict[str, int] = {}
    cycles = []

    def visit(m, path):
        state[m] = 1
        for n in sorted(graph[m]):
            if state.get(n) == 1:
                cycles.append(path[path.index(n):] + [n] if n in path else [m, n])
            elif n not in state:
                visit(n, path + [n])
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m, [m])
    assert cycles == [], cycles


def test_library_code_never_imports_the_cli():
    offenders = {m: sorted(i for i in _imports(p, top_level_only=False) if i.startswith("motiongen.commands") or i == "motiongen.cli")
                 for m, p in MODULES.items() if not (m.startswith("motiongen.commands") or m == "motiongen.cli")}
    assert {m: v for m, v in offenders.items() if v} == {}


def _unit(module: str) -> str:
    """The package (or top-level module) a module belongs to: motiongen.pipeline.run -> pipeline."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "motiongen"


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    state: dict[str, int] = {}
    found = []

    def visit(n, path):
        state[n] = 1
        for m in sorted(graph.get(n, ())):
            if state.get(m) == 1:
                found.append(path[path.index(m):] + [m])
            elif m not in state:
                visit(m, path + [m])
        state[n] = 2

    for n in sorted(graph):
        if n not in state:
            visit(n, [n])
    return found


def _lazy_graph() -> dict[str, set[str]]:
    """Every module's motiongen imports, those inside functions included (a lazy import is a dependency too)."""
    return {m: {i for i in _imports(p, top_level_only=False) if i in MODULES and i != m} for m, p in MODULES.items()
            if m != "motiongen"}   # the package's own __init__: the public facade over the API, at the very top


def test_no_import_cycles_between_modules_even_through_lazy_imports():
    assert _cycles(_lazy_graph()) == []


def test_packages_depend_one_way_even_through_lazy_imports():
    """The stages of docs/architecture.md §1: no package reaches back into one that depends on it."""
    graph: dict[str, set[str]] = {}
    for m, deps in _lazy_graph().items():
        graph.setdefault(_unit(m), set()).update(_unit(d) for d in deps if _unit(d) != _unit(m))
    assert _cycles(graph) == []
    # and the layering the architecture note states: a lower stage never imports a higher one
    order = ["core", "mocap", "represent", "ik", "models", "retarget", "exporters", "text", "clips", "pipeline"]
    for low, high in ((a, b) for i, a in enumerate(order) for b in order[i + 1:]):
        assert high not in graph.get(low, set()), f"{low} imports {high}"
