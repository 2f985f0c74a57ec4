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
# and links BUILD_DIR/npm/node to the Node.js that runs them (tests/support/npm_peers.hpp): the
# first `node` on PATH, or Debian's /usr/bin/node (tools/debian-packages.txt), that runs and is
# version 18 or later (pixelmatch 7 is an ES module), with the npm beside it. A node that comes
# first on PATH from elsewhere (an old nvm, a broken install) is passed over, not trusted.
#
# Idempotent and quick when they are present (no npm call then). Never fails the caller: without
# node and npm, or with the registry unreachable, it says so and exits 0, and the tests that need
# the peers skip with a message naming this script, which tools/dqanim test then reports as
# skips that may not happen (tests/allowed-skips.txt).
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

# The first working node of version 18 or later with an npm beside it, as a path.
working_node() {
  local candidate
  for candidate in $(type -ap node) /usr/bin/node; do
    [ -x "$candidate" ] && [ -x "${candidate%/*}/npm" ] || continue
    if "$candidate" -e 'process.exit(+process.versions.node.split(".")[0] >= 18 ? 0 : 1)' \
      >/dev/null 2>&1; then
      printf '%s\n' "$candidate"
      return 0
    fi
  done
  return 1
}

if ! node="$(working_node)"; then
  say "no node of version 18 or later with npm found: the pixelmatch, odiff and glTF validator checks will be skipped (install Debian's nodejs and npm to run them)"
  exit 0
fi
mkdir -p "$prefix"
ln -sfn "$node" "$prefix/node"
present && exit 0
say "installing pixelmatch 7.2, pngjs, odiff-bin and gltf-validator into ${modules} (node $("$node" --version) at $node)"
# npm's own `#!/usr/bin/env node` finds the chosen node first.
if ! PATH="${node%/*}:$PATH" timeout 300 "${node%/*}/npm" install --prefix "$prefix" --no-audit \
  --no-fund --loglevel=error pixelmatch@7.2 pngjs odiff-bin gltf-validator >&2; then
  say "npm install failed (registry unreachable?): the pixelmatch, odiff and glTF validator checks will be skipped"
  exit 0
fi
present || say "npm install finished but the peers are incomplete in $modules: the cross-checks will be skipped"
exit 0
