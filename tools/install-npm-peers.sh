#!/usr/bin/env bash
# Installs the image-comparison tools dqanim's tests and benchmark measure `dqanim diff` against
# into BUILD_DIR/npm/node_modules:
#   pixelmatch 7.2  the YIQ count `dqanim diff --metric yiq` must equal (tests/image)
#   pngjs           PNG reading for pixelmatch under node
#   odiff-bin       odiff, the speed peer of tests/benchmarks/diff_peers.sh
#   gltf-validator  the Khronos glTF validator every exported and test-written glTF file must
#                   pass with no errors (tests/preview/gltf_validator_test.cpp)
#
#   tools/install-npm-peers.sh BUILD_DIR
#
# Idempotent and quick when they are present (no npm call then). Never fails the caller: without
# npm, or with the registry unreachable, it says so and exits 0, and the tests that need the
# peers skip with a message naming this script.
set -uo pipefail

build_dir="${1:?usage: tools/install-npm-peers.sh BUILD_DIR}"
prefix="$build_dir/npm"
modules="$prefix/node_modules"
say() { printf 'dqanim: %s\n' "$*" >&2; }

# The installed version of package $1, empty when absent.
installed_version() {
  local manifest="$modules/$1/package.json"
  [ -f "$manifest" ] || return 0
  sed -n 's/^ *"version": *"\([^"]*\)".*/\1/p' "$manifest" | head -n 1
}

present() {
  case "$(installed_version pixelmatch)" in 7.2.*) ;; *) return 1 ;; esac
  [ -n "$(installed_version pngjs)" ] && [ -n "$(installed_version odiff-bin)" ] &&
    [ -n "$(installed_version gltf-validator)" ]
}

present && exit 0
if ! command -v npm >/dev/null 2>&1 || ! command -v node >/dev/null 2>&1; then
  say "node or npm not found: the pixelmatch, odiff and glTF validator checks will be skipped (install Node.js with npm to run them)"
  exit 0
fi
say "installing pixelmatch 7.2, pngjs, odiff-bin and gltf-validator into ${modules}"
mkdir -p "$prefix"
if ! timeout 300 npm install --prefix "$prefix" --no-audit --no-fund --loglevel=error \
  pixelmatch@7.2 pngjs odiff-bin gltf-validator >&2; then
  say "npm install failed (registry unreachable?): the pixelmatch, odiff and glTF validator checks will be skipped"
  exit 0
fi
present || say "npm install finished but the peers are incomplete in $modules: the cross-checks will be skipped"
exit 0
