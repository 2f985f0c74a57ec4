#!/usr/bin/env bash
# Tests of the golden suite itself (tests/golden/manifest.txt, `dqanim golden`); registered in
# CMakeLists.txt.
#
#   golden_selftest.sh catches DQANIM SOURCE_DIR OUT_DIR NAME STEM SED_EXPRESSION
#       Alters scenes/STEM.json with `sed SED_EXPRESSION` (the expression must change the file),
#       checks the altered scene against STEM's golden with STEM's entry of the manifest, and
#       passes only when the check fails with exit 1, printing the actual frame and a diff image
#       that exist. The scene must not load mesh files (they are relative to the scene file,
#       which moves to OUT_DIR).
#   golden_selftest.sh idempotent DQANIM SOURCE_DIR OUT_DIR
#       Runs `dqanim golden update` twice into OUT_DIR/update/ (which starts empty): the first
#       run adds every frame of the manifest, the second changes nothing (same bytes, same
#       modification times) and says so.
#   golden_selftest.sh noise DQANIM SOURCE_DIR OUT_DIR
#       Checks every scene rendered with Mesa's other software rasterizer (GALLIUM_DRIVER=softpipe),
#       the stand-in for another Mesa version or CPU: every frame must pass, and some must really
#       differ from the goldens (otherwise softpipe was not used and this proves nothing).
#   golden_selftest.sh covers SOURCE_DIR
#       Every scenes/*.json has an entry in the manifest and every entry has its golden frames.
set -euo pipefail

fail() { printf 'FAILED: %s\n' "$*"; exit 1; }

# entries SOURCE_DIR: the manifest's entry lines, comments dropped.
entries() { sed -e 's/#.*//' -e '/^[[:space:]]*$/d' "$1/tests/golden/manifest.txt"; }
# stemOf SCENE_PATH: helix_cube for ../../scenes/helix_cube.json.
stemOf() { local name="${1##*/}"; printf '%s\n' "${name%.json}"; }

catches() {
  local dqanim="$1" source="$2" out="$3/selftest/$4" stem="$5" expression="$6"
  rm -rf "$out"
  mkdir -p "$out"
  local scene="$out/$stem.json"
  sed "$expression" "$source/scenes/$stem.json" >"$scene"
  cmp -s "$scene" "$source/scenes/$stem.json" &&
    fail "sed '$expression' does not change scenes/$stem.json, so this test would prove nothing"
  echo "altered scene: $scene (sed '$expression')"
  local entry
  entry="$(entries "$source" | grep -E "^[^ ]*/$stem\.json[[:space:]]")" || fail "no entry for $stem"
  # The same frames and bounds, the altered scene, the golden frames of the original.
  printf '%s.json %s\n' "$stem" "${entry#* }" >"$out/manifest.txt"
  local status=0 log
  log="$("$dqanim" golden check "$out/manifest.txt" --golden "$source/tests/golden" \
    --out "$out/actual" 2>&1)" || status=$?
  printf '%s\n' "$log"
  [ "$status" -eq 1 ] || fail "the golden check of the altered scene exited $status, expected 1 (different)"
  local images image
  images="$(sed -n 's/^ *\(actual\|diff image\): *//p' <<<"$log")"
  [ -n "$images" ] || fail "no actual frame or diff image path is printed"
  while read -r image; do
    [ -f "$image" ] || fail "the printed image $image does not exist"
  done <<<"$images"
  echo "ok: the altered scene fails the golden check of $stem"
}

# snapshot DIR: every file's checksum and modification time, sorted.
snapshot() { (cd "$1" && find . -type f -printf '%P %T@\n' | sort && find . -type f -print0 | sort -z | xargs -0 sha256sum); }

idempotent() {
  local dqanim="$1" source="$2" goldens="$3/update"
  rm -rf "$goldens"
  local expected
  expected="$(entries "$source" | awk '{print $2}' | tr , '\n' | wc -l)"
  local first second manifest="$source/tests/golden/manifest.txt"
  first="$("$dqanim" golden update "$manifest" --golden "$goldens")"
  printf '%s\n' "$first"
  grep -qx "dqanim golden: $expected added, 0 changed, 0 removed, 0 unchanged" <<<"$first" ||
    fail "the first update into an empty folder should add all $expected frames"
  local before after
  before="$(snapshot "$goldens")"
  sleep 0.01  # a rewritten file would get a later modification time
  second="$("$dqanim" golden update "$manifest" --golden "$goldens")"
  printf '%s\n' "$second"
  [ "$second" = "dqanim golden: 0 added, 0 changed, 0 removed, $expected unchanged" ] ||
    fail "the second update should change nothing and print only the summary"
  after="$(snapshot "$goldens")"
  [ "$before" = "$after" ] || fail "the second update touched files: $(diff <(echo "$before") <(echo "$after"))"
  diff -r "$goldens" "$source/tests/golden" -x manifest.txt -x '*.sh' -x CMakeLists.txt -q ||
    fail "the updated frames are not the committed goldens"
  echo "ok: a second update leaves every byte and modification time as it was"
}

noise() {
  local dqanim="$1" source="$2" out="$3/selftest/softpipe" status=0
  rm -rf "$out"
  mkdir -p "$out"
  GALLIUM_DRIVER=softpipe "$dqanim" golden check "$source/tests/golden/manifest.txt" --json \
    >"$out/check.json" || status=$?
  [ "$status" -eq 0 ] || { cat "$out/check.json"; fail "a softpipe render is outside the bounds (exit $status)"; }
  local differing
  differing="$(python3 -c 'import json,sys
r = json.load(open(sys.argv[1]))
print(sum(1 for e in r["entries"] for i in e["images"] if i["differing_pixels"] > 0))' "$out/check.json")"
  [ "$differing" -gt 0 ] || fail "every softpipe frame equals its golden: GALLIUM_DRIVER=softpipe had no effect"
  echo "ok: $differing softpipe frames differ from their goldens, all within the bounds"
}

covers() {
  local source="$1" scene stem stems
  stems="$(entries "$source" | while read -r scene _; do stemOf "$scene"; done)"
  for scene in "$source"/scenes/*.json; do
    stem="$(stemOf "$scene")"
    grep -qx -- "$stem" <<<"$stems" || fail "scenes/$stem.json has no entry in tests/golden/manifest.txt"
  done
  local frames frame name
  while read -r scene frames _; do
    stem="$(stemOf "$scene")"
    for frame in ${frames//,/ }; do
      name="$(printf 'frame_%04d.png' "$frame")"
      [ -f "$source/tests/golden/$stem/$name" ] || fail "tests/golden/$stem/$name is missing (tools/dqanim update-golden)"
    done
  done < <(entries "$source")
  echo "ok: every example scene has an entry and golden frames"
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
