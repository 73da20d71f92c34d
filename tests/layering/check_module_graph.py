#!/usr/bin/env python3
"""Checks that the module graph drawn in docs/architecture.md (the mermaid
block: "a --> b" means a depends on b) is the build's: for every module, the
modules it can see (its dependencies, transitively) are the same in the
drawing and in the DEPENDS of toile_module() in src/toile/*/sources.cmake
(and the libraries toile_cli and toile_studio_lib link). Prints each
difference and exits with 1 when there is one.

Usage: check_module_graph.py REPO_ROOT
"""
import pathlib
import re
import sys


def closure(graph):
    seen = {}

    def reach(node, stack=()):
        if node in seen:
            return seen[node]
        if node in stack:
            raise SystemExit(f"cycle through {node}")
        out = set()
        for dep in graph.get(node, ()):
            out |= {dep} | reach(dep, stack + (node,))
        seen[node] = out
        return out

    return {node: reach(node) for node in graph}


def build_graph(root):
    graph = {}
    for sources in sorted((root / "src/toile").glob("*/sources.cmake")):
        text = sources.read_text(encoding="utf-8")
        m = re.search(r"toile_module\((\w+)(.*?)\)", text, re.S)
        if not m:
            continue
        deps = re.search(r"(?<!PRIVATE_)DEPENDS(.*?)(PRIVATE_DEPENDS|HEADERS|$)", m.group(2), re.S)
        words = deps.group(1).split() if deps else []
        graph[m.group(1)] = {w[len("toile_"):] for w in words if w.startswith("toile_")}
    graph.setdefault("base", set())
    for app, target, cmake in (("cli", "toile_cli", "src/cli/CMakeLists.txt"),
                               ("studio", "toile_studio_lib", "src/studio/CMakeLists.txt")):
        text = (root / cmake).read_text(encoding="utf-8")
        m = re.search(r"target_link_libraries\(" + target + r"\s+PUBLIC(.*?)(PRIVATE|\))", text, re.S)
        graph[app] = {w[len("toile_"):] for w in m.group(1).split() if w.startswith("toile_")}
    return graph


def drawn_graph(root):
    text = (root / "docs/architecture.md").read_text(encoding="utf-8")
    block = re.search(r"```mermaid\n(.*?)```", text, re.S).group(1)
    graph = {}
    for a, b in re.findall(r"^\s*(\w+)\s*-->\s*(\w+)\s*$", block, re.M):
        graph.setdefault(a, set()).add(b)
        graph.setdefault(b, set())
    return graph


def main(root):
    root = pathlib.Path(root)
    built, drawn = closure(build_graph(root)), closure(drawn_graph(root))
    problems = []
    for module in sorted(set(built) | set(drawn)):
        if module not in drawn:
            problems.append(f"{module}: in the build, not in docs/architecture.md's graph")
        elif module not in built:
            problems.append(f"{module}: drawn in docs/architecture.md, not a module of the build")
        elif built[module] != drawn[module]:
            problems.append(f"{module}: sees {sorted(built[module])} in the build, "
                            f"{sorted(drawn[module])} in docs/architecture.md")
    for p in problems:
        print(p)
    print(f"{len(built)} modules, {len(problems)} difference(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
