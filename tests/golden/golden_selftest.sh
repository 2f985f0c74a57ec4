#!/usr/bin/env bash
# Tests of the golden suite itself (tests/golden/golden.sh); registered in CMakeLists.txt.
#
#   golden_selftest.sh catches DQANIM SOURCE_DIR OUT_DIR NAME STEM SED_EXPRESSION
#       Alters scenes/STEM.json with `sed SED_EXPRESSION` (the expression must change the file),
#       renders the altered scene against STEM's golden and passes only when the check fails with
#       exit 1, printing the actual frames' folder and a diff image that exists. The scene must
#       not load mesh files (they are relative to the scene file, which moves to OUT_DIR).
#   golden_selftest.sh idempotent DQANIM SOURCE_DIR OUT_DIR
#       Runs the update twice into OUT_DIR/update/ (which starts empty): the first run adds every
#       frame of the table, the second changes nothing (same bytes, same modification times) and
#       says so.
#   golden_selftest.sh noise DQANIM SOURCE_DIR OUT_DIR
#       Renders every scene with Mesa's other software rasterizer (GALLIUM_DRIVER=softpipe), the
#       stand-in for another Mesa version or CPU: every check must pass, and the frames must really
#       differ from the goldens somewhere (otherwise softpipe was not used and this proves nothing).
#   golden_selftest.sh covers SOURCE_DIR
#       Every scenes/*.json has a row in tolerances.txt and every row has its golden frames.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
fail() { printf 'FAILED: %s\n' "$*"; exit 1; }

catches() {
  local dqanim="$1" source="$2" out="$3/selftest/$4" stem="$5" expression="$6"
  rm -rf "$out"
  mkdir -p "$out"
  local scene="$out/$stem.json"
  sed "$expression" "$source/scenes/$stem.json" >"$scene"
  cmp -s "$scene" "$source/scenes/$stem.json" &&
    fail "sed '$expression' does not change scenes/$stem.json, so this test would prove nothing"
  echo "altered scene: $scene (sed '$expression')"
  local status=0 log
  log="$(bash "$here/golden.sh" check "$dqanim" "$source" "$out" "$stem" "$scene" 2>&1)" || status=$?
  printf '%s\n' "$log"
  [ "$status" -eq 1 ] || fail "the golden check of the altered scene exited $status, expected 1 (different)"
  grep -qF "actual frames: $out/actual/$stem/" <<<"$log" || fail "the actual frames' folder is not printed"
  [ -n "$(ls "$out/actual/$stem"/*.png 2>/dev/null)" ] || fail "no actual frames in $out/actual/$stem/"
  local images
  images="$(sed -n 's/^golden:   diff image: *//p' <<<"$log")"
  [ -n "$images" ] || fail "no diff image path is printed"
  local image
  while read -r image; do
    [ -f "$image" ] || fail "the printed diff image $image does not exist"
  done <<<"$images"
  echo "ok: the altered scene fails the golden check of $stem"
}

# snapshot DIR: every file's checksum and modification time, sorted.
snapshot() { (cd "$1" && find . -type f -printf '%P %T@\n' | sort && find . -type f -print0 | sort -z | xargs -0 sha256sum); }

idempotent() {
  local dqanim="$1" source="$2" goldens="$3/update"
  rm -rf "$goldens"
  local expected
  expected="$(bash "$here/golden.sh" stems "$source" | while read -r stem; do
    sed -n "s/^$stem[[:space:]]\{1,\}\([0-9,]*\).*/\1/p" "$source/tests/golden/tolerances.txt" | tr , '\n'
  done | wc -l)"
  local first second
  first="$(bash "$here/golden.sh" update "$dqanim" "$source" "$goldens")"
  printf '%s\n' "$first"
  grep -qx "golden: $expected added, 0 changed, 0 removed, 0 unchanged in $goldens" <<<"$first" ||
    fail "the first update into an empty folder should add all $expected frames"
  local before after
  before="$(snapshot "$goldens")"
  sleep 0.01  # a rewritten file would get a later modification time
  second="$(bash "$here/golden.sh" update "$dqanim" "$source" "$goldens")"
  printf '%s\n' "$second"
  [ "$second" = "golden: 0 added, 0 changed, 0 removed, $expected unchanged in $goldens" ] ||
    fail "the second update should change nothing and print only the summary"
  after="$(snapshot "$goldens")"
  [ "$before" = "$after" ] || fail "the second update touched files: $(diff <(echo "$before") <(echo "$after"))"
  echo "ok: a second update-golden leaves every byte and modification time as it was"
}

noise() {
  local dqanim="$1" source="$2" out="$3/selftest/softpipe" stem status differing=0 golden
  rm -rf "$out"
  while read -r stem; do
    status=0
    GALLIUM_DRIVER=softpipe bash "$here/golden.sh" check "$dqanim" "$source" "$out" "$stem" ||
      status=$?
    [ "$status" -eq 0 ] || fail "$stem: the softpipe render is outside the bounds (exit $status)"
    for golden in "$source/tests/golden/$stem"/*.png; do
      cmp -s "$golden" "$out/actual/$stem/${golden##*/}" || differing=$((differing + 1))
    done
  done < <(bash "$here/golden.sh" stems "$source")
  [ "$differing" -gt 0 ] || fail "every softpipe frame equals its golden: GALLIUM_DRIVER=softpipe had no effect"
  echo "ok: $differing softpipe frames differ from their goldens, all within the bounds"
}

covers() {
  local source="$1" scene stem stems
  stems="$(bash "$here/golden.sh" stems "$source")"
  for scene in "$source"/scenes/*.json; do
    stem="${scene##*/}"
    stem="${stem%.json}"
    grep -qx -- "$stem" <<<"$stems" || fail "scenes/$stem.json has no row in tests/golden/tolerances.txt"
  done
  local frames frame name
  while read -r stem; do
    frames="$(sed -n "s/^$stem[[:space:]]\{1,\}\([0-9,]*\).*/\1/p" "$source/tests/golden/tolerances.txt")"
    for frame in ${frames//,/ }; do
      name="$(printf 'frame_%04d.png' "$frame")"
      [ -f "$source/tests/golden/$stem/$name" ] || fail "tests/golden/$stem/$name is missing (tools/dqanim update-golden)"
    done
  done <<<"$stems"
  echo "ok: every example scene has a row and golden frames"
}

mode="${1:-}"
[ $# -gt 0 ] && shift
case "$mode" in
  catches) catches "$@" ;;
  idempotent) idempotent "$@" ;;
  noise) noise "$@" ;;
  covers) covers "$@" ;;
  *) echo "usage: golden_selftest.sh catches|idempotent|noise|covers …" >&2; exit 2 ;;
esac
