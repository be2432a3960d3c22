#!/usr/bin/env bash
# Checks that the C++ sources follow .clang-format (clang-format 14). Files not yet reformatted
# are listed in .clang-format-pending: they are reformatted when next changed in earnest and
# taken off the list, which only shrinks. Every other file, and every new one, must be formatted.
# `--fix` formats the files it would reject (and takes formatted files off the list).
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
declare -A pending=()
if [ -f .clang-format-pending ]; then
  while IFS= read -r line; do
    [[ -z "$line" || "$line" == \#* ]] || pending["$line"]=1
  done < .clang-format-pending
fi
bad=0
formatted_pending=()
for f in "${files[@]}"; do
  [ -f "$f" ] || continue
  if "$format" --dry-run -Werror "$f" >/dev/null 2>&1; then
    [ -n "${pending[$f]:-}" ] && formatted_pending+=("$f")
    continue
  fi
  [ -n "${pending[$f]:-}" ] && continue
  if $fix; then
    "$format" -i "$f"
    echo "formatted $f"
  else
    echo "$f: not formatted (scripts/check-format.sh --fix, or clang-format -i $f)"
    bad=1
  fi
done
if [ ${#formatted_pending[@]} -gt 0 ]; then
  if $fix; then
    for f in "${formatted_pending[@]}"; do sed -i "\|^$f\$|d" .clang-format-pending; echo "off the pending list: $f"; done
  else
    echo "note: now formatted, take off .clang-format-pending: ${formatted_pending[*]}"
  fi
fi
exit $bad
