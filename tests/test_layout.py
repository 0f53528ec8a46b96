"""The house's layout (design.md): floors that import one way, no circle in the import graph
(deferred imports inside functions included), modules small enough to read, and rooms in
verification/ rather than a bag of files."""

import ast
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[1]
PACKAGES = ("store", "theory", "numerics", "verification", "report", "granaudit")
# each floor and the floors it may import from (design.md: theory <- numerics <- verification
# <- report, the command line on top; store is the ground floor under all of them)
MAY_IMPORT = {
    "store": {"store"},
    "theory": {"theory"},
    "numerics": {"store", "theory", "numerics"},
    "verification": {"store", "theory", "numerics", "verification"},
    "report": {"store", "theory", "numerics", "verification", "report"},
    "granaudit": set(PACKAGES),
}
# verification's rooms, the same way: measure <- runs <- decide <- collect; precision reads measure
ROOM_MAY_IMPORT = {
    "measure": {"measure"},
    "runs": {"measure", "runs"},
    "precision": {"measure", "precision"},
    "decide": {"measure", "runs", "decide"},
    "collect": {"measure", "runs", "precision", "decide", "collect"},
}
MAX_LINES = 400
MAX_DIRECT = 8  # modules directly in verification/ (design.md: rooms past about eight)


def modules() -> dict[str, pathlib.Path]:
    out = {}
    for package in PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            parts = path.relative_to(ROOT).with_suffix("").parts
            name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
            out[name] = path
    return out


def imports(path: pathlib.Path, known: set[str]) -> set[str]:
    """The project modules ``path`` imports anywhere in its body (deferred ones too)."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
        else:
            continue
        found |= {n for n in names if n in known}
    return found


def graph() -> dict[str, set[str]]:
    mods = modules()
    return {name: imports(path, set(mods)) - {name} for name, path in mods.items()}


def cycles(edges: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in edges[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(edges):
        if v not in index:
            visit(v)
    return out


def test_the_cycle_finder_finds_a_circle():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert cycles({"a": {"b"}, "b": set()}) == []


def test_the_import_graph_has_no_circle():
    found = cycles(graph())
    assert not found, f"import circles: {found}"


def test_floors_import_one_way():
    bad = [f"{a} imports {b}" for a, targets in graph().items() for b in sorted(targets)
           if b.split(".")[0] not in MAY_IMPORT[a.split(".")[0]]]
    assert not bad, "\n".join(bad)


def room(name: str) -> str | None:
    parts = name.split(".")
    return parts[1] if parts[0] == "verification" and len(parts) > 1 else None


def test_verification_rooms_import_one_way():
    bad = [f"{a} imports {b}" for a, targets in graph().items() if room(a)
           for b in sorted(targets) if room(b) and room(b) not in ROOM_MAY_IMPORT[room(a)]]
    assert not bad, "\n".join(bad)


def test_no_module_is_too_long_to_read():
    long = {str(p.relative_to(ROOT)): n for p in modules().values()
            if (n := len(p.read_text().splitlines())) > MAX_LINES}
    assert not long, long


def test_verification_is_in_rooms():
    direct = sorted(p.name for p in (ROOT / "verification").glob("*.py"))
    assert len(direct) <= MAX_DIRECT, direct
