#!/usr/bin/env python3
"""layers.py SOURCE_DIR BUILD_DIR [--tree TREE]

The dependency direction of docs/architecture.md, from the compiler's own view of every
#include: each library source and header, apps/, python/ and bench/ are preprocessed with
their build command (build/compile_commands.json; headers with the union of its include
paths) and `-H`, which prints each file the preprocessor opens, nested under the file that
included it. So angle-bracket, quoted and relative includes, macros and subfolders all
count as the compiler resolves them. Every edge from a project file is checked:

  - a group includes itself and the groups below it (GROUPS), never above or beside;
  - a detail/ header is included only from its own layer's sources and detail headers
    (never from a public header, which is installed without them);
  - a third-party header only where THIRD_PARTY allows it, and nothing unknown.

--tree TREE checks instead only the own files of TREE, a copy of the source tree made of
links into SOURCE_DIR, each classified by its place in TREE: tests/cli/layers_planted.py
plants violations there. Exit 1 with one line per violation, 0 when there are none."""

import concurrent.futures
import json
import os
import re
import shlex
import subprocess
import sys

# Each group and the groups it includes directly (the closure is allowed).
GROUPS = {
    "fields": [],
    "models": ["fields"],
    "estimation": ["models"],
    "controller_interface": ["models"],
    "controllers": ["controller_interface"],
    "world": ["fields"],
    "engine": ["models", "estimation", "world", "controller_interface"],
    "sitl": ["engine"],
    "render": ["models", "world"],
    "scenario/config": ["controllers", "sitl"],
    "scenario/run": ["scenario/config"],
    "scenario/batch": ["scenario/run"],
    "scenario/learn": ["scenario/run"],
    "scenario/video": ["scenario/run", "render"],
    "umbrella": ["scenario/batch", "scenario/learn", "scenario/video"],
    "apps": ["umbrella"],
    "python": ["umbrella"],
    "bench": ["umbrella"],
}

# Third-party libraries by where their headers are, and who may include them: a regex on
# the including file's path in the tree, or "public" for a library that a public header
# of the named group exposes (so every group above it may include it too).
THIRD_PARTY = [
    # (library, path prefixes, where)
    ("Eigen", ["/usr/include/eigen3/"], r".*"),
    ("Bullet", ["/usr/include/bullet/"], r"engine/([a-z0-9_]+\.cpp|detail/.*)|bench/bench_engine\.cpp"),
    ("yaml-cpp", ["/usr/include/yaml-cpp/"], r"scenario/[a-z_]+/([a-z0-9_]+\.cpp|detail/.*)"),
    ("assimp", ["/usr/include/assimp/"], r"world/mesh\.cpp"),
    ("OpenGL", ["/usr/include/GL/", "/usr/include/KHR/"], r"render/([a-z0-9_]+\.cpp|detail/.*)"),
    ("FFmpeg", ["/usr/include/x86_64-linux-gnu/libav", "/usr/include/x86_64-linux-gnu/libsw"],
     r"render/([a-z0-9_]+\.cpp|detail/.*)"),
    ("FreeType", ["/usr/include/freetype2/"], r"render/([a-z0-9_]+\.cpp|detail/.*)"),
    ("libpng", ["/usr/include/libpng", "/usr/include/png"], r"render/([a-z0-9_]+\.cpp|detail/.*)"),
    ("nlohmann-json", ["/usr/include/nlohmann/"], "public scenario/run"),
    ("pybind11", ["/usr/include/pybind11/"], r"python/.*"),
    ("Python", ["/usr/include/python3", "/usr/include/x86_64-linux-gnu/python3"], r"python/.*"),
    ("CLI11", ["/usr/include/CLI/"], r"(apps|bench)/.*"),
    ("Open MPI", ["/usr/lib/x86_64-linux-gnu/openmpi/", "/usr/include/x86_64-linux-gnu/openmpi/"],
     r"apps/quadsim_mpi\.cpp"),
    ("Google Benchmark", ["/usr/include/benchmark/"], r"bench/.*"),
    ("POSIX sockets", ["/usr/include/arpa/", "/usr/include/netinet/"], r"sitl/[a-z0-9_]+\.cpp"),
]
# The C and C++ standard libraries, POSIX and the kernel's headers: anyone may.
SYSTEM = re.compile(r"/usr/(include/c\+\+/|lib/gcc/|include/x86_64-linux-gnu/(bits|sys|gnu|asm|c\+\+)/|"
                    r"include/(linux|asm-generic)/|include/[a-z0-9_-]+\.h$)")
NOT_SYSTEM = {"/usr/include/png.h", "/usr/include/pngconf.h", "/usr/include/zlib.h", "/usr/include/mpi.h"}

CHECKED = ("fields", "models", "estimation", "controllers", "world", "engine", "sitl", "render", "scenario", "apps",
           "python", "bench", "include")


def closure(group):
    seen, todo = set(), [group]
    while todo:
        g = todo.pop()
        if g not in seen:
            seen.add(g)
            todo.extend(GROUPS[g])
    return seen


def group_of(rel):
    """(group, is_detail) of a path relative to the tree, or None outside the layers."""
    parts = rel.split("/")
    if rel == "include/quadsim/quadsim.hpp":
        return "umbrella", False
    if parts[0] not in CHECKED or parts[0] == "include" or len(parts) < 2:
        return None
    detail = "detail" in parts[1:-1]
    if parts[0] == "scenario":
        return (f"scenario/{parts[1]}" if len(parts) > 2 else None), detail
    if rel == "controllers/interface.hpp":
        return "controller_interface", False
    return parts[0], detail


def layer_of(group):
    return group.split("/")[0]


def library_of(path):
    """The third-party library of an absolute header path, "system", or None (unknown)."""
    for name, prefixes, _ in THIRD_PARTY:
        if any(path.startswith(p) for p in prefixes):
            return name
    if SYSTEM.match(path) and path not in NOT_SYSTEM:
        return "system"
    return None


def third_party_allowed(name, rel, group):
    where = next(w for n, _, w in THIRD_PARTY if n == name)
    if where.startswith("public "):
        return where.split()[1] in closure(group)
    return re.fullmatch(where, rel) is not None


class Tree:
    """Where a file is: the source tree, or a planted tree (its own files, not its links
    into the source tree)."""

    def __init__(self, source, planted=None):
        self.source = os.path.realpath(source)
        self.planted = os.path.realpath(planted) if planted else None

    def rel(self, path):
        real = os.path.realpath(path)
        for root in (self.planted, self.source):
            if root and real.startswith(root + "/"):
                return os.path.relpath(real, root)
        return None

    def checked(self, rel):
        return rel is not None and group_of(rel) is not None and group_of(rel)[0] is not None

    def own_files(self):
        """The files to check that no build command names: every file of the layers in
        the source tree, or only the planted tree's own."""
        roots = [self.planted] if self.planted else [os.path.join(self.source, top) for top in CHECKED]
        for root in roots:
            for folder, dirs, files in os.walk(root):
                dirs.sort()
                for name in sorted(files):
                    path = os.path.join(folder, name)
                    if name.endswith((".hpp", ".h", ".cpp")) and self.checked(self.rel(path)) and \
                            os.path.realpath(path).startswith(os.path.realpath(root)):
                        yield path


def edges(command, directory, file):
    """Each (includer, included) the preprocessor opens for `file`, as absolute paths."""
    args = shlex.split(command)
    keep = [args[0]]
    skip = False
    for a in args[1:]:
        if skip:
            skip = False
        elif a in ("-o", "-c", "-MF", "-MT", "-MQ"):
            skip = True
        elif keep[-1] in ("-I", "-isystem", "-iquote", "-D", "-include"):
            keep.append(a)
        elif a.startswith(("-I", "-isystem", "-iquote", "-D", "-std", "-include")):
            keep.append(a)
    run = subprocess.run(keep + ["-x", "c++", "-E", "-H", file, "-o", os.devnull], cwd=directory,
                         capture_output=True, text=True)
    if run.returncode != 0:
        raise RuntimeError(f"{file}: the preprocessor failed:\n{run.stderr.strip()}")
    stack = [os.path.abspath(file)]
    found = []
    for line in run.stderr.splitlines():
        m = re.match(r"^(\.+) (.*)$", line)
        if not m:
            continue
        depth = len(m.group(1))
        path = os.path.normpath(os.path.join(directory, m.group(2)))
        del stack[depth:]
        found.append((stack[-1], path))
        stack.append(path)
    return found


def violation(tree, includer, included):
    """Why `includer` may not include `included`, or None."""
    rel = tree.rel(includer)
    if rel is None:
        return None  # an edge inside a third-party library
    where = group_of(rel)
    if where is None or where[0] is None:
        return None
    group, includer_detail = where
    target = tree.rel(included)
    if target is not None:
        to = group_of(target)
        if to is None or to[0] is None:
            return f"includes {target}, which is outside the layers"
        to_group, to_detail = to
        if to_group not in closure(group):
            return f"includes {target}: {group} may not depend on {to_group}"
        if to_detail:
            public_header = not includer_detail and not rel.endswith(".cpp")
            if public_header:
                return f"includes {target}: a public header includes no detail/ header (they are not installed)"
            if layer_of(to_group) != layer_of(group) and rel != "bench/bench_engine.cpp":
                return f"includes {target}: a detail/ header is {layer_of(to_group)}'s own"
        return None
    name = library_of(os.path.realpath(included))
    if name is None:
        return f"includes {included}, of no known library (THIRD_PARTY in tests/cli/layers.py)"
    if name != "system" and not third_party_allowed(name, rel, group):
        return f"includes {included}: {name} is not for {rel}"
    return None


def jobs(tree, build):
    """(command, directory, file) for every file to check: a build's sources with their
    own command (not with --tree), its headers (and with --tree every file) with the union
    of every include path."""
    with open(os.path.join(build, "compile_commands.json")) as f:
        commands = json.load(f)
    includes, out, seen, built_tops = [], [], set(), set()
    for c in commands:
        args = shlex.split(c["command"])
        for i, a in enumerate(args):
            flag = a if a.startswith("-I") else ("-isystem " + args[i + 1]) if a == "-isystem" else None
            if flag and flag not in includes:
                includes.append(flag)
        rel = tree.rel(c["file"])
        if not tree.planted and tree.checked(rel):
            out.append((c["command"], c["directory"], c["file"]))
            seen.add(os.path.realpath(c["file"]))
            built_tops.add(rel.split("/")[0])
    union = " ".join(["c++", "-std=c++20"] + includes)
    out += [(union, build, path) for path in tree.own_files()
            if os.path.realpath(path) not in seen and (tree.planted or built(tree.rel(path), built_tops))]
    return out


def built(rel, built_tops):
    """Whether a file no command names belongs to what this configuration builds: a
    header of a top folder some built source is in. A source no command names, and the
    headers of a part left out (QUADSIM_MPI=OFF leaves out quadsim_mpi.cpp, whose <mpi.h>
    no other command finds; QUADSIM_PYTHON=OFF python/, whose <Python.h> likewise), are
    the business of the build that has them."""
    return not rel.endswith(".cpp") and rel.split("/")[0] in built_tops


def main(argv):
    if len(argv) not in (3, 5) or (len(argv) == 5 and argv[3] != "--tree"):
        print(__doc__.splitlines()[0], file=sys.stderr)
        return 2
    tree = Tree(argv[1], argv[4] if len(argv) == 5 else None)
    build = os.path.abspath(argv[2])
    work = jobs(tree, build)
    bad = set()
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        for found in pool.map(lambda j: edges(*j), work):
            for includer, included in found:
                why = violation(tree, includer, included)
                if why:
                    bad.add(f"{tree.rel(includer)}: {why}")
    for line in sorted(bad):
        print(line, file=sys.stderr)
    if bad:
        print(f"layers: {len(bad)} include(s) against docs/architecture.md", file=sys.stderr)
        return 1
    print(f"ok: {len(work)} files include only what their layer may")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv))
    except RuntimeError as e:
        print(f"layers: {e}", file=sys.stderr)
        sys.exit(1)
