#!/usr/bin/env bash
# The house style (.clang-format) and the size rule, checked over every tracked C++ source; writes a
# JUnit result per check so each counts in ./test.sh's summary.
# usage: check_format.sh RESULT_DIR
set -uo pipefail
ws=$(cd "$(dirname "$0")/.." && pwd)
results=${1:-$ws/build/test_results/style}
mkdir -p "$results"
cd "$ws"
record() {  # NAME FAILURE-MESSAGE(empty: passed)
  local failure=""
  [ -n "$2" ] && failure="<failure message=\"$(printf '%s' "$2" | sed 's/&/\&amp;/g; s/"/\&quot;/g; s/</\&lt;/g')\"/>"
  printf '<testsuite name="style" tests="1" failures="%d" errors="0"><testcase classname="style" name="%s">%s</testcase></testsuite>\n' \
    "$([ -n "$2" ] && echo 1 || echo 0)" "$1" "$failure" > "$results/style-$1.xml"
}
mapfile -t sources < <(git ls-files '*.cpp' '*.h')

unformatted=()
for file in "${sources[@]}"; do
  clang-format --dry-run --Werror "$file" > /dev/null 2>&1 || unformatted+=("$file")
done
if [ ${#unformatted[@]} -eq 0 ]; then
  record clang_format ""
  echo "style: ${#sources[@]} sources follow .clang-format"
else
  record clang_format "not formatted (run clang-format -i): ${unformatted[*]}"
  echo "style: not formatted (run clang-format -i on them): ${unformatted[*]}" >&2
fi

# No source file outside tests over 600 lines.
long=()
for file in "${sources[@]}"; do
  case "$file" in */test/*|test/*) continue ;; esac
  [ "$(wc -l < "$file")" -gt 600 ] && long+=("$file ($(wc -l < "$file") lines)")
done
if [ ${#long[@]} -eq 0 ]; then
  record file_size ""
else
  record file_size "over 600 lines: ${long[*]}"
  echo "style: over 600 lines: ${long[*]}" >&2
fi
[ ${#unformatted[@]} -eq 0 ] && [ ${#long[@]} -eq 0 ]
