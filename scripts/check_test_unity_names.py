#!/usr/bin/env python3
"""Lists names that two test sources of one test executable both define at file scope.

Test executables are unity builds (tests/CMakeLists.txt, PB_TEST_UNITY_BATCH): the sources of one
executable are compiled in batches, so two files' anonymous-namespace helpers with the same name
clash as soon as a batch holds both. The batches change when files are added; this scan finds the
clashes for every possible batching. Usage: scripts/check_test_unity_names.py BUILD_DIR
(exit 1 and one line per clash when there are any).
"""
import pathlib
import re
import sys

# Namespace-scope definitions as tests write them: at column 0, a constant or a function.
DEFINITION = re.compile(
    r"^(?:static\s+|inline\s+)?(?:constexpr\s+|const\s+)*[A-Za-z_][\w:<>,\s\*&]*?[\s\*&]"
    r"([A-Za-z_]\w*)\s*(?:\(|=|\[|\{)")
SKIP = {"TEST", "TEST_F", "TEST_P", "TYPED_TEST", "INSTANTIATE_TEST_SUITE_P", "main", "operator"}


def file_scope_names(path):
    names = set()
    depth = 0
    anonymous_depth = []
    for line in pathlib.Path(path).read_text(errors="replace").splitlines():
        stripped = line.strip()
        if depth == 0 or (anonymous_depth and depth == anonymous_depth[-1]) or line[:1].isalpha():
            m = DEFINITION.match(line)
            if m and m.group(1) not in SKIP and not line.startswith(("namespace", "using", "return", "class", "struct")):
                names.add(m.group(1))
            m2 = re.match(r"^(?:struct|class)\s+([A-Za-z_]\w*)\s*[:{]", line)
            if m2:
                names.add(m2.group(1))
        depth += line.count("{") - line.count("}")
    return names


def unity_sources(build):
    targets = {}
    for unity in pathlib.Path(build, "tests").rglob("Unity/unity_*_cxx.cxx"):
        target = unity.parent.parent.name
        for inc in re.findall(r'#include "([^"]+)"', unity.read_text()):
            targets.setdefault(target, set()).add(inc)
    return targets


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    clashes = []
    for target, sources in sorted(unity_sources(build).items()):
        seen = {}
        for src in sorted(sources):
            for name in file_scope_names(src):
                seen.setdefault(name, []).append(src)
        for name, files in sorted(seen.items()):
            if len(files) > 1:
                clashes.append(f"{target}: {name} in {', '.join(files)}")
    for c in clashes:
        print(c)
    return 1 if clashes else 0


if __name__ == "__main__":
    sys.exit(main())
