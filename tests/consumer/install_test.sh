#!/usr/bin/env bash
# The installed package, used from outside the source tree (ctest `install.consumer`).
#
#   install_test.sh BUILD_DIR SOURCE_DIR WORK_DIR [CMAKE ARGS...]
#
# 1. `cmake --install BUILD_DIR --prefix WORK_DIR/prefix`.
# 2. tests/consumer/project with find_package(dqanim COMPONENTS kinematics): configures without
#    looking up glm, assimp, nlohmann_json or pkg-config (none of them is in its CMake cache), and
#    its ScLerp program runs.
# 3. The same with a plain find_package(dqanim) while glm, assimp and nlohmann_json cannot be found
#    (CMAKE_DISABLE_FIND_PACKAGE_*).
# 4. find_package(dqanim COMPONENTS mechanism) linking dqanim::mechanism: the program of
#    project/mechanism_consumer.cpp prints the JSON report of Example 6.24 (exact too), byte for
#    byte what the installed `dqanim factor --exact` prints.
# 5. find_package(dqanim COMPONENTS preview) linking dqanim::preview: the 13-line SceneRenderer
#    program (project/preview_consumer.cpp) writes frames 0 and 61 of every installed example
#    scene, each byte for byte the file the installed `dqanim render SCENE --frames I:I` writes
#    (the label, shadow, trails and ghosts included).
# 6. The installed Python package (PREFIX/lib/python3/dist-packages, Debian's python3): its
#    Scene.write_frame gives the same bytes for frame 61 of every scene.
# 7. The installed bin/dqanim, run in WORK_DIR, renders the installed default scene (which the
#    test first cuts to 3 frames, so that a render of the source tree's copy, 120 frames, fails).
#
# CMAKE ARGS (the compiler, sanitizer flags) go to every configure of the consumer. Exit 0 when
# all steps pass, 77 when no GL context can be made (the test is skipped), 1 otherwise.
set -euo pipefail

build_dir="$1" source_dir="$2" work="$3"
shift 3
cmake_args=("$@")
prefix="$work/prefix"

say() { printf 'install_test: %s\n' "$*"; }
fail() { say "FAIL: $*"; exit 1; }

rm -rf "$work"
mkdir -p "$work"
say "cmake --install $build_dir --prefix $prefix"
cmake --install "$build_dir" --prefix "$prefix" >"$work/install.log" || {
  cat "$work/install.log"
  fail "cmake --install failed"
}
[ -x "$prefix/bin/dqanim" ] || fail "no $prefix/bin/dqanim"
[ -f "$prefix/share/dqanim/scenes/helix_cube.json" ] || fail "no installed scenes"
[ -f "$prefix/share/dqanim/docs/scene.schema.json" ] || fail "no installed scene schema (the scenes name it)"
[ ! -e "$prefix/include/glad" ] || fail "glad's headers were installed (they are private)"
# Every "docs/NAME.md" that a --help or a message of the CLI names is installed, as a path from
# PREFIX/share/doc/dqanim (the footer of `dqanim --help` says so).
docs_named=$(grep -ohE 'docs/[a-z0-9_-]+\.md' "$source_dir"/tools/cli/*.cpp "$source_dir"/tools/cli/*.hpp | sort -u)
[ -n "$docs_named" ] || fail "found no docs/*.md named by the CLI's sources"
for doc in $docs_named; do
  [ -f "$prefix/share/doc/dqanim/$doc" ] || fail "the CLI names $doc, not installed in $prefix/share/doc/dqanim"
done
[ -f "$prefix/share/doc/dqanim/README.md" ] || fail "no installed README.md"
"$prefix/bin/dqanim" --help | grep -qF "$prefix/share/doc/dqanim" ||
  fail "dqanim --help does not name the installed docs ($prefix/share/doc/dqanim)"

# configure NAME ARGS...: configures the consumer project into $work/NAME.
configure() {
  local name="$1"
  shift
  say "configuring the consumer ($name)"
  cmake -S "$source_dir/tests/consumer/project" -B "$work/$name" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" "${cmake_args[@]}" "$@" \
    >"$work/$name.configure.log" 2>&1 || {
    cat "$work/$name.configure.log"
    fail "configuring the consumer ($name) failed"
  }
}
build() {
  cmake --build "$work/$1" >"$work/$1.build.log" 2>&1 || {
    cat "$work/$1.build.log"
    fail "building the consumer ($1) failed"
  }
}
# not_looked_up NAME: none of the GL, mesh, JSON or PNG packages appears in NAME's cache.
not_looked_up() {
  local found
  found="$(grep -E '^(glm|assimp|nlohmann_json)_DIR|^PKG_CONFIG_EXECUTABLE' \
    "$work/$1/CMakeCache.txt" || true)"
  [ -z "$found" ] || fail "the kinematics-only consumer ($1) looked up other packages: $found"
}

configure kinematics -DDQANIM_CONSUMER=kinematics
not_looked_up kinematics
build kinematics
"$work/kinematics/kinematics_consumer" || fail "kinematics_consumer (COMPONENTS kinematics)"

configure kinematics-plain -DDQANIM_CONSUMER=kinematics-plain \
  -DCMAKE_DISABLE_FIND_PACKAGE_glm=ON -DCMAKE_DISABLE_FIND_PACKAGE_assimp=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON
not_looked_up kinematics-plain
build kinematics-plain
"$work/kinematics-plain/kinematics_consumer" || fail "kinematics_consumer (plain find_package)"

configure mechanism -DDQANIM_CONSUMER=mechanism
build mechanism
example="$source_dir/tests/polynomial/data/example_6_24.json"
"$work/mechanism/mechanism_consumer" "$example" >"$work/mechanism.json" ||
  fail "mechanism_consumer (COMPONENTS mechanism)"
"$prefix/bin/dqanim" factor --exact "$example" >"$work/factor.json" || fail "dqanim factor --exact"
cmp "$work/mechanism.json" "$work/factor.json" ||
  fail "the mechanism consumer's report differs from dqanim factor --exact's"
say "ok: the mechanism component factors as dqanim factor does"

configure preview -DDQANIM_CONSUMER=preview
build preview
# consumer_frame SCENE I: frame I of SCENE through the consumer, compared with the CLI's file.
consumer_frame() {
  local scene="$1" frame="$2" stem status=0
  stem="$(basename "$scene" .json)"
  "$work/preview/preview_consumer" "$scene" "$frame" "$work/consumer/$stem-$frame.png" || status=$?
  [ "$status" -ne 77 ] || exit 77
  [ "$status" -eq 0 ] || fail "preview_consumer $stem $frame exited with $status"
  "$prefix/bin/dqanim" render "$scene" --frames "$frame:$frame" -o "$work/cli/$stem" --quiet ||
    fail "dqanim render $stem --frames $frame:$frame failed"
  cmp "$work/consumer/$stem-$frame.png" "$(printf '%s/cli/%s/frame_%04d.png' "$work" "$stem" "$frame")" ||
    fail "frame $frame of $stem: the SceneRenderer's file differs from dqanim render's"
}
mkdir -p "$work/consumer" "$work/cli"
# No GL: the consumer cannot draw (exit 1); the test is skipped when the installed CLI says so too.
if ! "$prefix/bin/dqanim" render "$prefix/share/dqanim/scenes/helix_cube.json" --frames 0:0 \
  -o "$work/gl-probe" --quiet 2>"$work/gl-probe.log"; then
  grep -q "No OpenGL context" "$work/gl-probe.log" && { cat "$work/gl-probe.log"; exit 77; }
  cat "$work/gl-probe.log"
  fail "the installed dqanim could not render a frame"
fi
scenes=("$prefix"/share/dqanim/scenes/*.json)
[ ${#scenes[@]} -ge 10 ] || fail "only ${#scenes[@]} installed example scenes"
for scene in "${scenes[@]}"; do
  consumer_frame "$scene" 0
  consumer_frame "$scene" 61
done
say "ok: the SceneRenderer wrote ${#scenes[@]} scenes' frames 0 and 61 as dqanim render does"

# The installed Python package (when the build has one), imported from outside the source tree by
# Debian's python3: Scene.write_frame gives the bytes of the installed CLI's frame 61 of every
# scene, and the package names the installed binary as its mesh importer.
if [ -d "$build_dir/python/dqanim" ]; then
  site="$prefix/lib/python3/dist-packages"
  [ -f "$site/dqanim/__init__.py" ] || fail "no Python package in $site"
  (cd "$work" && PYTHONPATH="$site" PYTHONDONTWRITEBYTECODE=1 /usr/bin/python3 - "$prefix" "$work" \
    "${scenes[@]}" <<'PY') || fail "the installed Python package"
import os, pathlib, sys
import dqanim
prefix, work, scenes = sys.argv[1], pathlib.Path(sys.argv[2]), sys.argv[3:]
assert dqanim.__file__.startswith(prefix), dqanim.__file__
assert dqanim._scene._mesh_helper() == os.path.join(prefix, "bin", "dqanim")
for scene in scenes:
    stem = pathlib.Path(scene).stem
    out = work / "python" / f"{stem}-61.png"
    dqanim.load_scene(scene).write_frame(61, out)
    cli = work / "cli" / stem / "frame_0061.png"
    assert out.read_bytes() == cli.read_bytes(), f"{stem}: frame 61 differs from {cli}"
print(f"install: ok: the installed Python package wrote {len(scenes)} scenes' frame 61 as dqanim render does")
PY
fi

# The installed binary's default scene is the installed one: cut to 3 frames, it renders 3.
sed -i 's/"frames": 120/"frames": 3/' "$prefix/share/dqanim/scenes/helix_cube.json"
grep -q '"frames": 3' "$prefix/share/dqanim/scenes/helix_cube.json" ||
  fail "could not edit the installed helix_cube.json"
mkdir -p "$work/run"
(cd "$work/run" && "$prefix/bin/dqanim" render -o "$work/out" --quiet) ||
  fail "the installed dqanim render failed"
(cd "$work/run" && "$prefix/bin/dqanim" render -o "$work/out0" --frames 0:0 --quiet) ||
  fail "the installed dqanim render --frames 0:0 failed"
[ -s "$work/out0/frame_0000.png" ] || fail "the installed dqanim wrote no frame_0000.png"
frames=("$work"/out/frame_*.png)
[ ${#frames[@]} -eq 3 ] ||
  fail "the installed dqanim rendered ${#frames[@]} frames, not the installed scene's 3"
say "ok: installed package configures, links and renders from $prefix"
