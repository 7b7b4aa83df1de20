#!/usr/bin/env python3
"""layers_planted.py SOURCE_DIR BUILD_DIR WORK_DIR

The layer check (layers.py) sees each kind of violation: a tree of links into the source
tree gets one planted file at a time, and layers.py --tree must exit 1 with the line that
names it. A planted file that breaks no rule must pass, so the check cannot fail
everything either."""

import os
import shutil
import subprocess
import sys

# (planted file, its text, the line layers.py must print; None: it must pass)
PLANTS = [
    ("scenario/run/planted_angle.cpp", "#include <quadsim/render/renderer.hpp>\n",
     "scenario/run/planted_angle.cpp: includes render/renderer.hpp: scenario/run may not depend on render"),
    ("scenario/config/planted_quoted.cpp", '#include "quadsim/scenario/run/run.hpp"\n',
     "scenario/config/planted_quoted.cpp: includes scenario/run/run.hpp: "
     "scenario/config may not depend on scenario/run"),
    ("world/planted_relative.cpp", '#include "../engine/sim.hpp"\n',
     "world/planted_relative.cpp: includes engine/sim.hpp: world may not depend on engine"),
    ("world/planted_macro.cpp", "#define HEADER <quadsim/engine/input.hpp>\n#include HEADER\n",
     "world/planted_macro.cpp: includes engine/input.hpp: world may not depend on engine"),
    ("models/extra/planted_subfolder.hpp", '#include "quadsim/controllers/cascade.hpp"\n',
     "models/extra/planted_subfolder.hpp: includes controllers/cascade.hpp: models may not depend on controllers"),
    ("scenario/run/planted_detail.cpp", '#include "quadsim/engine/detail/physics.hpp"\n',
     "scenario/run/planted_detail.cpp: includes engine/detail/physics.hpp: a detail/ header is engine's own"),
    ("scenario/run/planted_public.hpp", '#include "quadsim/scenario/config/detail/schema.hpp"\n',
     "scenario/run/planted_public.hpp: includes scenario/config/detail/schema.hpp: "
     "a public header includes no detail/ header (they are not installed)"),
    ("engine/planted_public.hpp", "#include <LinearMath/btVector3.h>\n",
     "engine/planted_public.hpp: includes /usr/include/bullet/LinearMath/btVector3.h: "
     "Bullet is not for engine/planted_public.hpp"),
    ("python/planted_yaml.cpp", "#include <yaml-cpp/yaml.h>\n",
     "python/planted_yaml.cpp: includes /usr/include/yaml-cpp/yaml.h: yaml-cpp is not for python/planted_yaml.cpp"),
    ("bench/planted_bullet.cpp", "#include <btBulletDynamicsCommon.h>\n",
     "bench/planted_bullet.cpp: includes /usr/include/bullet/btBulletDynamicsCommon.h: "
     "Bullet is not for bench/planted_bullet.cpp"),
    ("models/planted_zlib.cpp", "#include <zlib.h>\n",
     "models/planted_zlib.cpp: includes /usr/include/zlib.h, of no known library (THIRD_PARTY in tests/cli/layers.py)"),
    ("scenario/run/planted_fine.cpp",
     '#include <nlohmann/json.hpp>\n#include "quadsim/scenario/config/detail/csv_table.hpp"\n'
     '#include "quadsim/scenario/config/spec.hpp"\n', None),
]


def link_tree(source, tree):
    """TREE/<top> -> SOURCE/<top> for every top-level entry."""
    shutil.rmtree(tree, ignore_errors=True)
    os.makedirs(tree)
    for name in os.listdir(source):
        if name not in (".git", "build"):
            os.symlink(os.path.join(source, name), os.path.join(tree, name))


def plant(tree, rel, text):
    """Writes TREE/rel, turning each linked folder on its way into a real one of links."""
    folder = tree
    for part in rel.split("/")[:-1]:
        folder = os.path.join(folder, part)
        if os.path.islink(folder):
            target = os.readlink(folder)
            os.unlink(folder)
            os.makedirs(folder)
            for name in os.listdir(target):
                os.symlink(os.path.join(target, name), os.path.join(folder, name))
        os.makedirs(folder, exist_ok=True)
    with open(os.path.join(tree, rel), "w") as f:
        f.write(text)


def main(source, build, work):
    checker = os.path.join(os.path.dirname(os.path.abspath(__file__)), "layers.py")
    failures = 0
    for rel, text, expected in PLANTS:
        tree = os.path.join(work, "tree")
        link_tree(os.path.realpath(source), tree)
        plant(tree, rel, text)
        run = subprocess.run([sys.executable, checker, source, build, "--tree", tree], capture_output=True, text=True)
        lines = run.stderr.splitlines()
        if expected is None:
            ok = run.returncode == 0
        else:
            ok = run.returncode == 1 and expected in lines and len(lines) == 2
        print(f"{'ok' if ok else 'FAIL'}: {rel}")
        if not ok:
            print(f"  exit {run.returncode}, expected {0 if expected is None else 1}\n  expected: {expected}\n"
                  f"  stderr: {run.stderr.strip()}")
            failures += 1
    if failures:
        print(f"{failures} of {len(PLANTS)} planted files were not judged as they should be")
        return 1
    print(f"ok: every one of the {len(PLANTS) - 1} planted violations fails, the planted allowed file passes")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        print(__doc__.splitlines()[0], file=sys.stderr)
        sys.exit(2)
    sys.exit(main(*sys.argv[1:]))
