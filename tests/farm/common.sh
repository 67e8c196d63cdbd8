# Helpers of the farm tests (tests/farm/*_test.sh).

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# The frame files of a folder, one name a line, sorted.
frame_names() { (cd "$1" && ls -1 | grep -E '\.png$' | sort); }

# Why frame $2 is not byte-identical to the reference frame $1: both files are copied to a folder
# that outlives the test's work folder, and `lambert diff` (the binary in $lambert) says whether
# the pixels differ or only the encoded bytes do. Prints one line for the failure message.
frame_difference() {
  local ref=$1 got=$2 kept pixels
  kept=$(mktemp -d "${TMPDIR:-/tmp}/lambert-farm-differs.XXXXXX")
  cp -p -- "$ref" "$kept/reference-$(basename "$ref")"
  cp -p -- "$got" "$kept/got-$(basename "$got")"
  pixels=$("$lambert" diff "$ref" "$got" 2>&1 | tail -n 1) || true
  echo "both kept in $kept; lambert diff: $pixels"
}

# Every frame of folder $2 is byte-identical to the same frame of the reference folder $1, and
# the two hold the same frames.
same_frames() {
  local ref=$1 got=$2 name
  [[ "$(frame_names "$ref")" == "$(frame_names "$got")" ]] ||
    fail "$got holds other frames than $ref: $(diff <(frame_names "$ref") <(frame_names "$got") | head -5 | tr '\n' ' ')"
  while read -r name; do
    cmp -s "$ref/$name" "$got/$name" ||
      fail "$got/$name differs from the unsharded $ref/$name ($(frame_difference "$ref/$name" "$got/$name"))"
  done < <(frame_names "$ref")
}

# "inode mtime" of every frame of a folder, one a line with its name.
identities() { (cd "$1" && stat -c '%n %i %.9Y' -- *.png | sort); }

# A number field of a summary file.
summary_field() { python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$1" "$2"; }
