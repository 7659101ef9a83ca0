#!/usr/bin/env bash
# Sources are listed by name in the build lists (no file(GLOB)): a .cpp that no CMakeLists.txt
# names is never compiled, and nothing says so. This checks that every .cpp under the given
# folders (default: the repository's code folders) is named by the CMakeLists.txt of its own
# folder or of a folder above it: by its path from that folder (src/render/frame.cpp) or, for a
# test program, by its name alone (test_cells), or for a fuzz target by its crackfx_add_fuzzer
# name (fuzz_frame_list.cpp: crackfx_add_fuzzer(frame_list). Prints each unlisted file; exit 1
# if any.
set -euo pipefail
root=$(cd "${1:-$(dirname "$0")/../..}" && pwd)
shift || true
folders=("$@")
[ ${#folders[@]} -eq 0 ] && folders=(app bench core host plugin tests)
cd "$root"

listed() {  # listed FILE: 0 when a CMakeLists.txt at or above FILE's folder names it
  local file=$1 dir rel name
  name=$(basename "$file" .cpp)
  dir=$(dirname "$file")
  while :; do
    if [ -f "$dir/CMakeLists.txt" ]; then
      rel=${file#"$dir"/}
      if grep -qwF -- "$rel" "$dir/CMakeLists.txt" || grep -qw -- "$name" "$dir/CMakeLists.txt" ||
        grep -qF -- "crackfx_add_fuzzer(${name#fuzz_} " "$dir/CMakeLists.txt"; then
        return 0
      fi
    fi
    [ "$dir" = . ] && return 1
    dir=$(dirname "$dir")
  done
}

missing=0
checked=0
while IFS= read -r file; do
  checked=$((checked + 1))
  if ! listed "$file"; then
    echo "not in any CMakeLists.txt: $file (add it to its folder's source list)"
    missing=$((missing + 1))
  fi
done < <(find "${folders[@]}" -name '*.cpp' -not -path '*/corpus/*' | sort)
[ "$checked" -gt 0 ] || { echo "no .cpp found under ${folders[*]}" >&2; exit 1; }
echo "$checked sources checked, $missing not listed"
[ "$missing" -eq 0 ]
