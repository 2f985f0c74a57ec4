#!/usr/bin/env bash
# The golden-image suite of the example scenes; the table is tests/golden/tolerances.txt.
#
#   golden.sh check DQANIM SOURCE_DIR OUT_DIR STEM [SCENE]
#       Renders STEM's golden frames into OUT_DIR/actual/STEM/ and compares them with
#       SOURCE_DIR/tests/golden/STEM/ within the row's bounds (`dqanim diff`); diff images of
#       failing frames go to OUT_DIR/diff/STEM/. SCENE (default SOURCE_DIR/scenes/STEM.json)
#       renders another scene file against the same golden. Exit 0 within bounds, 1 different
#       (the paths of the actual and diff images are printed), 2 an error.
#   golden.sh update DQANIM SOURCE_DIR [GOLDEN_DIR]
#       Re-renders every golden of the table into GOLDEN_DIR (default SOURCE_DIR/tests/golden).
#       A frame is rewritten only when its bytes change; every frame added, changed or removed is
#       printed, with a summary line.
#   golden.sh stems SOURCE_DIR
#       The table's scene stems, one per line.
#
# Every golden frame is `dqanim render SCENE --size 160x120 --frames i:i --png small` (the
# scene's samples; zlib keeps the goldens small).
set -euo pipefail

readonly kSize=160x120

say() { printf 'golden: %s\n' "$*"; }
die() { printf 'golden: %s\n' "$*" >&2; exit 2; }

# table SOURCE_DIR: the table's rows without comments, "stem frames bounds…" (blank lines dropped).
table() {
  local file="$1/tests/golden/tolerances.txt" line
  [ -f "$file" ] || die "$file: no such file"
  while IFS= read -r line; do
    line="${line%%#*}"
    [ -n "${line//[[:space:]]/}" ] && printf '%s\n' "$line"
  done <"$file"
}

# row SOURCE_DIR STEM: sets row_frames (array of frame numbers) and row_bounds (array of options).
row() {
  local stem frames rest
  while read -r stem frames rest; do
    if [ "$stem" = "$2" ]; then
      IFS=, read -ra row_frames <<<"$frames"
      read -ra row_bounds <<<"$rest"
      return 0
    fi
  done < <(table "$1")
  die "$2: no row in $1/tests/golden/tolerances.txt"
}

# renderFrames DQANIM SCENE DIR FRAME…: the golden frames of SCENE into DIR (emptied first).
renderFrames() {
  local dqanim="$1" scene="$2" dir="$3" frame
  shift 3
  rm -rf "$dir"
  mkdir -p "$dir"
  for frame in "$@"; do
    "$dqanim" render "$scene" -o "$dir" --size "$kSize" --frames "$frame:$frame" --png small --force --quiet ||
      die "rendering frame $frame of $scene failed (dqanim render exit $?)"
  done
}

check() {
  [ $# -ge 4 ] || die "usage: golden.sh check DQANIM SOURCE_DIR OUT_DIR STEM [SCENE]"
  local dqanim="$1" source="$2" out="$3" stem="$4"
  local scene="${5:-$source/scenes/$stem.json}"
  local golden="$source/tests/golden/$stem" actual="$out/actual/$stem" diff="$out/diff/$stem"
  row "$source" "$stem"
  [ -d "$golden" ] || die "$golden: no golden frames (tools/dqanim update-golden renders them)"
  renderFrames "$dqanim" "$scene" "$actual" "${row_frames[@]}"
  rm -rf "$diff"
  local status=0
  "$dqanim" diff "$golden" "$actual" "${row_bounds[@]}" --diff "$diff" || status=$?
  if [ "$status" -ne 0 ]; then
    say "$stem: the render differs from the golden beyond ${row_bounds[*]} (dqanim diff exit $status)"
    say "  golden frames: $golden/"
    say "  actual frames: $actual/"
    local image
    for image in "$diff"/*.png; do
      [ -f "$image" ] && say "  diff image:    $image"
    done
    say "  if the change is intended: tools/dqanim update-golden"
  fi
  return "$status"
}

update() {
  [ $# -ge 2 ] || die "usage: golden.sh update DQANIM SOURCE_DIR [GOLDEN_DIR]"
  local dqanim="$1" source="$2"
  local goldens="${3:-$source/tests/golden}"
  mkdir -p "$goldens"
  # Rendered next to the goldens, so that a changed frame is moved into place atomically.
  update_work="$(mktemp -d "$goldens/.update.XXXXXX")"
  trap 'rm -rf "$update_work"' EXIT
  local work="$update_work"
  local added=0 changed=0 removed=0 unchanged=0 stem frames rest new old name
  while read -r stem frames rest; do
    row "$source" "$stem"
    renderFrames "$dqanim" "$source/scenes/$stem.json" "$work/$stem" "${row_frames[@]}"
    mkdir -p "$goldens/$stem"
    local -A rendered=()
    for new in "$work/$stem"/*.png; do
      name="${new##*/}"
      rendered[$name]=1
      old="$goldens/$stem/$name"
      if [ ! -f "$old" ]; then
        mv "$new" "$old"
        say "added     $stem/$name"
        added=$((added + 1))
      elif cmp -s "$old" "$new"; then
        unchanged=$((unchanged + 1))
      else
        # The first line of an exact comparison says how much changed.
        say "changed   $stem/$name: $("$dqanim" diff "$old" "$new" 2>&1 | head -n 1 |
          sed 's/^[^(]*(\(.*\))$/\1/')"
        mv "$new" "$old"
        changed=$((changed + 1))
      fi
    done
    for old in "$goldens/$stem"/*.png; do
      [ -f "$old" ] || continue
      name="${old##*/}"
      if [ -z "${rendered[$name]:-}" ]; then
        rm -f "$old"
        say "removed   $stem/$name (not a golden frame of the table any more)"
        removed=$((removed + 1))
      fi
    done
  done < <(table "$source")
  local scene
  for scene in "$source"/scenes/*.json; do
    stem="${scene##*/}"
    stem="${stem%.json}"
    table "$source" | awk -v s="$stem" '$1 == s {found = 1} END {exit !found}' ||
      say "warning: scenes/$stem.json has no row in tests/golden/tolerances.txt"
  done
  say "$added added, $changed changed, $removed removed, $unchanged unchanged in $goldens"
}

stems() {
  [ $# -ge 1 ] || die "usage: golden.sh stems SOURCE_DIR"
  local stem rest
  while read -r stem rest; do printf '%s\n' "$stem"; done < <(table "$1")
}

mode="${1:-}"
[ $# -gt 0 ] && shift
case "$mode" in
  check) check "$@" ;;
  update) update "$@" ;;
  stems) stems "$@" ;;
  *) die "usage: golden.sh check|update|stems … (see the top of tests/golden/golden.sh)" ;;
esac
