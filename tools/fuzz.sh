#!/usr/bin/env bash
# Builds dqanim's libFuzzer harnesses with clang (preset `fuzz`, build/fuzz) and runs each one for
# a bounded time, then prints executions, coverage and findings per harness.
#
#   tools/fuzz.sh [SECONDS]      seconds per harness (default 60)
#   FUZZ_HARNESSES="png factor" tools/fuzz.sh 30    only some of them (scene, scene_motion, png,
#                                                   factor, mesh, gltf, trajectory, policy,
#                                                   golden_manifest)
#
# Each harness starts from its seeds (the example files and the bad-input corpus; see
# tests/fuzz/CMakeLists.txt) and keeps what it learns in build/fuzz/corpus/<harness>. A crash,
# abort, leak or hang (> 10 s for one input) is saved as build/fuzz/findings/<harness>/*; copy it to
# tests/fuzz/regressions/<harness>/ so that the replay tests keep it fixed. Exit status 1 when
# anything was found. Logs: build/fuzz/logs/<harness>.log.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
harnesses="${FUZZ_HARNESSES:-scene scene_motion png factor mesh gltf trajectory policy golden_manifest}"
build_dir="$root/build/fuzz"

say() { printf 'fuzz: %s\n' "$*" >&2; }

case "$seconds" in
  '' | *[!0-9]*) say "SECONDS must be a whole number, got '$seconds'"; exit 2 ;;
esac

install_missing_packages() {
  local wanted=() missing=() pkg
  while read -r pkg; do
    pkg="${pkg%%#*}"; pkg="${pkg//[[:space:]]/}"
    [ -n "$pkg" ] && wanted+=("$pkg")
  done < <(cat "$root/tools/debian-packages.txt" "$root/tools/fuzz-packages.txt")
  for pkg in "${wanted[@]}"; do
    dpkg-query -W -f='${db:Status-Abbrev}' "$pkg" 2>/dev/null | grep -q '^ii' || missing+=("$pkg")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  say "installing missing Debian packages: ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    say "not root: run as root: apt-get install -y ${missing[*]}"
    exit 2
  fi
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" \
    >/dev/null
}

seeds_of() {
  # The seed directories, from the same list the replay tests use.
  sed -n "s/^set(${1}_fuzz_seeds \"\(.*\)\")$/\1/p" "$root/tests/fuzz/CMakeLists.txt" | tr ';' ' '
}

install_missing_packages
if [ ! -f "$build_dir/build.ninja" ]; then
  say "configuring (fuzz preset) in build/fuzz"
  (cd "$root" && cmake --preset fuzz) >/dev/null
fi
(cd "$root" && cmake --build --preset fuzz) >&2

mkdir -p "$build_dir/logs"
summary=()
found=0
for harness in $harnesses; do
  corpus="$build_dir/corpus/$harness"
  findings="$build_dir/findings/$harness"
  log="$build_dir/logs/$harness.log"
  mkdir -p "$corpus" "$findings"
  seeds=()
  for dir in $(seeds_of "$harness") "tests/fuzz/regressions/$harness"; do
    [ -d "$root/$dir" ] && seeds+=("$root/$dir")
  done
  say "$harness: ${seconds}s from ${#seeds[@]} seed directories"
  before="$(find "$findings" -type f | wc -l)"
  # -timeout: one input longer than 10 s is a hang; -rss_limit_mb: more than 2 GiB is a bug
  # (every parser bounds its allocations far below that); -max_len: enough for every seed.
  set +e
  # Leaks inside Debian's assimp on malformed files are assimp's (tests/fuzz/lsan_assimp.supp).
  (cd "$build_dir" && LSAN_OPTIONS="suppressions=$root/tests/fuzz/lsan_assimp.supp:print_suppressions=0" \
    "$build_dir/tests/fuzz/${harness}_fuzzer" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" "${seeds[@]}") >"$log" 2>&1
  status=$?
  set -e
  after="$(find "$findings" -type f | wc -l)"
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  cov="$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)"
  ft="$(grep -o 'ft: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)"
  units="$(find "$corpus" -type f | wc -l)"
  new=$((after - before))
  [ "$status" -ne 0 ] || [ "$new" -gt 0 ] && found=1
  summary+=("$(printf '%-7s %4ss  %10s runs  cov %5s  ft %6s  corpus %5s  findings %s (exit %s)' \
    "$harness" "$seconds" "${runs:-?}" "${cov:-?}" "${ft:-?}" "$units" "$new" "$status")")
done

printf '%s\n' "${summary[@]}"
if [ "$found" -ne 0 ]; then
  say "findings in build/fuzz/findings/ (logs in build/fuzz/logs/)"
  exit 1
fi
