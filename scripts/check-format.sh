#!/usr/bin/env bash
# Checks that every C++ source follows .clang-format (clang-format 14), with no exemptions.
# `--fix` formats the files it would reject.
set -euo pipefail
cd "$(dirname "$0")/.."
format=$(command -v clang-format-14 || command -v clang-format || true)
if [ -z "$format" ]; then
  echo "check-format: clang-format 14 is not installed (scripts/install-deps.sh installs it)" >&2
  exit 2
fi
fix=false
[ "${1:-}" = "--fix" ] && fix=true
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.cpp' '*.h' | sort)
else
  mapfile -t files < <(find . -path ./build -prune -o \( -name '*.cpp' -o -name '*.h' \) -print | sed 's|^\./||' | sort)
fi
bad=0
for f in "${files[@]}"; do
  [ -f "$f" ] || continue
  "$format" --dry-run -Werror "$f" >/dev/null 2>&1 && continue
  if $fix; then
    "$format" -i "$f"
    echo "formatted $f"
  else
    echo "$f: not formatted (scripts/check-format.sh --fix, or clang-format -i $f)"
    bad=1
  fi
done
exit $bad
