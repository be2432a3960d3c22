#!/usr/bin/env bash
# web/src/modes.ts must be exactly what `lightshop-modes --typescript` prints from the table;
# LIGHTSHOP_UPDATE_GOLDEN=1 rewrites it (as the compiler's golden files).
set -euo pipefail
generator=$1 file=$2
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
"$generator" --typescript >"$tmp"
if [ "${LIGHTSHOP_UPDATE_GOLDEN:-}" = 1 ]; then
  cp "$tmp" "$file"
  exit 0
fi
if ! diff -u "$file" "$tmp"; then
  echo "error: $file differs from the mode table (regenerate with LIGHTSHOP_UPDATE_GOLDEN=1)" >&2
  exit 1
fi
