#!/bin/bash
# layers.sh SOURCE_DIR
# The dependency direction (docs/architecture.md), from every #include of every layer:
# a layer includes only itself and the layers below it, Bullet stays in engine/'s .cpp
# files and engine/detail/, yaml-cpp in scenario/'s, assimp in world/mesh.cpp, GL in
# render/, and the engine sees of the controllers only their interface.
set -u
source "$(dirname "$0")/common.sh"
src=$1
cd "$src" || fail "no $src"
bad=0
check() {  # LAYER ALLOWED_REGEX: every "quadsim/..." include of LAYER's files matches
  local layer=$1 allowed=$2
  while IFS= read -r hit; do
    echo "layer $layer: $hit" >&2
    bad=1
  done < <(grep -Hn '#include "quadsim/' "$layer"/*.?pp "$layer"/detail/*.?pp 2>/dev/null |
           grep -Ev "#include \"quadsim/($allowed)")
}
check fields 'fields/'
check models 'fields/|models/'
check controllers 'fields/|models/|controllers/'
check world 'fields/|world/'
check engine 'fields/|models/|world/|engine/|controllers/interface\.hpp'
check render 'fields/|models/|world/|render/'
check scenario 'fields/|models/|controllers/|world/|engine/|render/|scenario/'
check python 'fields/|models/|controllers/|world/|engine/|render/|scenario/'
only_in() {  # PATTERN ALLOWED_FILES_REGEX: the pattern is included only by those files
  local pattern=$1 allowed=$2
  while IFS= read -r file; do
    echo "$file includes $pattern" >&2
    bad=1
  done < <(grep -l "#include <$pattern" fields/* models/* controllers/* world/* engine/*.?pp engine/detail/* render/*.?pp render/detail/* \
             scenario/*.?pp scenario/detail/* apps/*.?pp 2>/dev/null | grep -Ev "^($allowed)$")
}
only_in 'bt\|LinearMath\|BulletCollision' 'engine/[a-z_]+\.cpp|engine/detail/[a-z_]+\.hpp'
only_in 'yaml-cpp' 'scenario/[a-z_]+\.cpp|scenario/detail/schema\.hpp'
only_in 'assimp' 'world/mesh\.cpp'
only_in 'GL/' 'render/[a-z_]+\.cpp|render/detail/[a-z_]+\.hpp'
[ "$bad" = 0 ] || fail "the layers include what they must not"
echo "ok: every layer includes only the layers below it"
