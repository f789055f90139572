#!/usr/bin/env python3
"""Checks that every project include points down the layers of DESIGN.md's data flow.

Layers, bottom to top: datasets/core/ (the shared vocabulary: Status, Pose, images, frames,
trajectories; every module may include it); the rest of datasets/; renderers/ and methods/
(siblings: both above datasets, neither includes the other, except that a method may take the
renderer interfaces renderers/renderer.h and renderers/depth_views.h); reports/ (the result model: it includes only the core
vocabulary); experiments/ (everything). tests/ and scripts/ may include anything.
Usage: scripts/check_layers.py SOURCE_DIR (exit 1 and one line per upward include, file:line).
"""
import pathlib
import re
import sys

MODULES = ("datasets", "renderers", "methods", "reports", "experiments")
# What each module may include besides itself.
ALLOWED = {
    "datasets": set(),
    "renderers": {"datasets"},
    "methods": {"datasets"},
    "reports": set(),
    "experiments": {"datasets", "renderers", "methods", "reports"},
}
# Single headers a module may include from a module it otherwise may not (an interface, not an
# implementation): a method with a rendered likelihood takes a Renderer or a DepthViewRenderer.
ALLOWED_HEADERS = {"methods": {"renderers/renderer.h", "renderers/depth_views.h"}}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
SOURCE_SUFFIXES = {".h", ".hpp", ".cpp", ".cc"}


def upward_includes(root):
    for module in MODULES:
        for path in sorted((root / module).rglob("*")):
            if path.suffix not in SOURCE_SUFFIXES or not path.is_file():
                continue
            for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = m.group(1)
                target_module = target.split("/", 1)[0]
                if target_module not in MODULES or target_module == module:
                    continue
                if target.startswith("datasets/core/"):
                    continue
                if target_module in ALLOWED[module] or target in ALLOWED_HEADERS.get(module, set()):
                    continue
                yield f"{path.relative_to(root)}:{number}: {module}/ includes {target} (a layer above or beside it)"


def main(argv):
    if len(argv) != 2:
        print("usage: check_layers.py SOURCE_DIR", file=sys.stderr)
        return 2
    root = pathlib.Path(argv[1])
    problems = list(upward_includes(root))
    for line in problems:
        print(line)
    if problems:
        print(f"{len(problems)} include(s) point up the layers (DESIGN.md, data flow)")
        return 1
    print("every include points down the layers")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
