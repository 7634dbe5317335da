#!/usr/bin/env bash
# Checks that every C++ source follows .clang-format (Google style, 100 columns): lists the
# files clang-format would change and exits 1 if there are any. A CTest test
# (Style.EverySourceFollowsClangFormat). To fix a file: clang-format -i FILE.
# Usage: scripts/check-format.sh [clang-format program]
set -euo pipefail
cd "$(dirname "$0")/.."
clang_format="${1:-clang-format}"
sources() {
  git ls-files '*.cpp' '*.h' '*.inc' 2>/dev/null ||
    find src apps bench tests tools \( -name '*.cpp' -o -name '*.h' -o -name '*.inc' \) -print
}
report=$(mktemp)
trap 'rm -f "$report"' EXIT
# Batches of files, two clang-format processes at a time; each complaint names its file.
if sources | xargs -P 2 -n 40 "$clang_format" --dry-run -Werror 2>"$report"; then
  echo "every source follows .clang-format"
  exit 0
fi
grep -o '^[^:]*:[0-9]*:[0-9]*: error' "$report" | cut -d: -f1 | sort -u |
  sed 's/$/: not as .clang-format writes it (clang-format -i FILE)/'
echo "$(grep -o '^[^:]*:[0-9]*:[0-9]*: error' "$report" | cut -d: -f1 | sort -u | wc -l) file(s) not formatted"
exit 1
