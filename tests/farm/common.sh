# Helpers of the farm tests (tests/farm/*_test.sh).

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# The frame files of a folder, one name a line, sorted.
frame_names() { (cd "$1" && ls -1 | grep -E '\.png$' | sort); }

# Every frame of folder $2 is byte-identical to the same frame of the reference folder $1, and
# the two hold the same frames.
same_frames() {
  local ref=$1 got=$2 name
  [[ "$(frame_names "$ref")" == "$(frame_names "$got")" ]] ||
    fail "$got holds other frames than $ref: $(diff <(frame_names "$ref") <(frame_names "$got") | head -5 | tr '\n' ' ')"
  while read -r name; do
    cmp -s "$ref/$name" "$got/$name" || fail "$got/$name differs from the unsharded $ref/$name"
  done < <(frame_names "$ref")
}

# "inode mtime" of every frame of a folder, one a line with its name.
identities() { (cd "$1" && stat -c '%n %i %.9Y' -- *.png | sort); }

# A number field of a summary file.
summary_field() { python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$1" "$2"; }
