"""The structure of the package: layers point down and there are no import circles.

The import graph is read from the sources (every import statement, inside functions too, since
an import inside a function only hides a circle).  Layers, top to bottom:

    entry points     cli, __main__, run, viewer, demo, toolkits, mesh, batch, lab
    GL clients       glut, glu
    GL namespaces    gl, softgl itself
    entry points     api                        (validate, store state, call the pipeline)
    the pipeline     pipeline, state.derived    (the stage list and the per-draw contract)
    the stages       vertex, primitive, raster, fragment, lighting, pixels
    the floor        state, geometry, framebuffer, context, _parallel, _jit, constants, errors
"""
import ast
import os

import pytest

ROOT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "softgl")
ABOVE_API = {"cli", "__main__", "run", "viewer", "demo", "toolkits", "mesh", "batch", "lab",
             "glut", "glu", "gl", "api", "explain"}
STAGES = {"vertex", "primitive", "raster", "fragment", "lighting", "pixels"}
FLOOR = {"state", "geometry", "framebuffer", "_parallel", "_jit", "constants", "errors"}


def _modules():
    out = {}
    for root, dirs, files in os.walk(ROOT):
        dirs[:] = [d for d in dirs if d != "__pycache__"]
        for f in files:
            if f.endswith(".py"):
                rel = os.path.relpath(os.path.join(root, f), ROOT)[:-3].split(os.sep)
                if rel[-1] == "__init__":
                    rel = rel[:-1]
                out[".".join(["softgl"] + rel)] = os.path.join(root, f)
    return out


def _graph():
    mods = _modules()
    graph = {}
    for name, path in mods.items():
        is_pkg = path.endswith("__init__.py")
        package = name if is_pkg else name.rsplit(".", 1)[0]
        edges = set()
        for node in ast.walk(ast.parse(open(path).read())):
            targets = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    parts = package.split(".")
                    parts = parts[:len(parts) - node.level + 1]
                    base = ".".join(parts + ([base] if base else []))
                targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in mods else base
                           for a in node.names]
            for t in targets:
                while t and t not in mods:
                    t = t.rpartition(".")[0]
                if t and t.startswith("softgl") and t != name:
                    edges.add(t)
        graph[name] = edges
    return graph


def _top(name):
    parts = name.split(".")
    return parts[1] if len(parts) > 1 else "softgl"


def test_there_are_no_import_circles():
    graph = _graph()
    # a package's __init__ importing its own submodules is how packages are built, not a circle
    def edges(m):
        return [t for t in graph[m] if not t.startswith(m + ".")]
    state, stack, circles = {}, [], []

    def visit(m):
        state[m] = 1
        stack.append(m)
        for t in edges(m):
            if state.get(t) == 1:
                circles.append(stack[stack.index(t):] + [t])
            elif t not in state:
                visit(t)
        stack.pop()
        state[m] = 2
    for m in sorted(graph):
        if m not in state:
            visit(m)
    assert not circles, "import circles: " + "; ".join(" -> ".join(c) for c in circles)


@pytest.mark.parametrize("layer,forbidden", [
    (STAGES | FLOOR | {"pipeline", "context"}, {"api"}),
    (STAGES | FLOOR | {"context"}, {"pipeline"}),
    (FLOOR | {"context"}, STAGES - {"pixels"}),
])
def test_layers_point_down(layer, forbidden):
    graph = _graph()
    bad = []
    for m, targets in graph.items():
        if _top(m) in layer and m != "softgl.state.derived":
            bad += [f"{m} -> {t}" for t in targets if _top(t) in forbidden]
    assert not bad, "imports that point up: " + ", ".join(sorted(bad))


def test_the_stages_never_import_the_per_draw_derivation():
    graph = _graph()
    bad = [f"{m} -> softgl.state.derived" for m, t in graph.items()
           if _top(m) in STAGES and "softgl.state.derived" in t]
    assert not bad, bad
