#!/usr/bin/env python3
"""Fails on an #include that goes up a layer (docs/architecture.md).

Usage: check_layers.py [ROOT]   (ROOT: the source tree, by default this script's repository)

Every C++ file belongs to the module whose folder is the longest prefix of its path. A file may include its own
module's headers and those of any module on a lower level; never a higher level, and never another module of its
own level (the worlds' backends and the policies are peers: a policy never includes a backend, a backend never
includes a policy). Includes that name no module of the tree (system and library headers) are not checked. A C++
file outside every module is an error too, so a new folder must be given its place here.

It also refuses the system headers in BANNED_HEADERS anywhere in the tree, tests included.
"""
import pathlib
import re
import sys

# The layer order, lowest first, written once. Each entry is one level; modules on one level are peers.
LAYERS = [
    ["core"],                                     # vocabulary: boxes, errors, JSON, atomic files, generators
    ["inference"],                                # the Sec. III model
    ["env/motion", "env/media"],                  # URDF, arm, OMPL, grasps; PNG and video encoding: no world
    ["env"],                                      # the World interface, domains, cost models, world registry
    ["env/shelf_sim", "env/mujoco", "planners"],  # the worlds' backends and the search policies
    ["benchmark"],                                # suites, runner, reports, videos, demos, micro-benchmarks
    ["python"],                                   # the Python module (and the Python policies the program loads)
    ["cli"],                                      # the rummage program
    ["tests"],                                    # may include anything
]
LEVEL = {module: level for level, modules in enumerate(LAYERS) for module in modules}
SOURCE_SUFFIXES = {".h", ".hpp", ".cc", ".cpp"}
SKIPPED_FOLDERS = {".git", "build", "out", "results"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
SYSTEM_INCLUDE = re.compile(r'^\s*#\s*include\s+<([^>]+)>')
# Headers no file may use, and why.
BANNED_HEADERS = {
    "regex": "libstdc++'s std::regex recurses once per character and overflows the stack on long input; "
             "scan with a loop or parse with the format's parser",
}


def module_of(relative_path):
    """The module whose folder is the longest prefix of relative_path (a POSIX path), or None."""
    best = None
    for module in LEVEL:
        if relative_path == module or relative_path.startswith(module + "/"):
            if best is None or len(module) > len(best):
                best = module
    return best


def source_files(root):
    for path in sorted(root.rglob("*")):
        relative = path.relative_to(root)
        if relative.parts and (relative.parts[0] in SKIPPED_FOLDERS or relative.parts[0].startswith("build")):
            continue
        if path.is_file() and path.suffix in SOURCE_SUFFIXES:
            yield relative


def check(root):
    problems = []
    for relative in source_files(root):
        here = module_of(relative.as_posix())
        if here is None:
            problems.append(f"{relative}: in no layer; give its folder a place in scripts/check_layers.py")
            continue
        text = (root / relative).read_text(encoding="utf-8", errors="replace")
        for number, line in enumerate(text.splitlines(), start=1):
            banned = SYSTEM_INCLUDE.match(line)
            if banned and banned.group(1) in BANNED_HEADERS:
                problems.append(f"{relative}:{number}: includes <{banned.group(1)}>: {BANNED_HEADERS[banned.group(1)]}")
            match = INCLUDE.match(line)
            if not match:
                continue
            name = match.group(1)
            # An include next to the file (e.g. "test_helpers.h") belongs to the file's own folder.
            beside = (relative.parent / name).as_posix()
            target = module_of(name) if not (root / beside).exists() else module_of(beside)
            if target is None or target == here:
                continue
            if LEVEL[target] > LEVEL[here]:
                problems.append(f"{relative}:{number}: {here} includes {name} of {target}, a higher layer")
            elif LEVEL[target] == LEVEL[here]:
                problems.append(f"{relative}:{number}: {here} includes {name} of {target}, a peer of its layer")
    return problems


def main(argv):
    root = pathlib.Path(argv[1] if len(argv) > 1 else pathlib.Path(__file__).resolve().parent.parent).resolve()
    if not root.is_dir():
        print(f"check_layers: {root}: no such folder", file=sys.stderr)
        return 2
    problems = check(root)
    for problem in problems:
        print(problem, file=sys.stderr)
    files = sum(1 for _ in source_files(root))
    if problems:
        print(f"check_layers: {len(problems)} include(s) against the layer order in {files} files", file=sys.stderr)
        return 1
    print(f"check_layers: {files} files, every include goes down or stays in its module")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
