#!/usr/bin/env bash
# Every C++ file of the repository follows .clang-format (bench/original is built against the
# authors' code and keeps its own layout). Usage: check_format.sh SOURCE_DIR
set -euo pipefail
cd "$1"
command -v clang-format > /dev/null || { echo "FAIL: clang-format is not installed (deploy/install-deps.sh)"; exit 1; }
if git rev-parse --git-dir > /dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cc' '*.h' | grep -v '^bench/original/')
else
  mapfile -t files < <(find common master worker tests bench -name '*.cc' -o -name '*.h' | grep -v '^bench/original/')
fi
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run --Werror "$f" > /dev/null 2>&1 || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "FAIL: ${#bad[@]} file(s) differ from .clang-format; fix with: clang-format -i ${bad[*]}"
  exit 1
fi
echo "format: ${#files[@]} files follow .clang-format"
