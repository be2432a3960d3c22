# Sourced (not run) by examples/make-data.sh and scripts/web.sh, which set `lsfield`.
# gen FILE ARGS...: runs `lsfield ARGS... -o FILE` unless FILE exists; written under a temporary
# name and renamed, so an interrupted run leaves no half-written light field behind. With
# gen_quiet set, lsfield's output is dropped and nothing is said.
gen() {
  local file=$1
  shift
  [ -e "$file" ] && return 0
  mkdir -p "$(dirname "$file")"
  local tmp="${file%.lsf}.tmp$$.lsf"
  if [ -n "${gen_quiet:-}" ]; then
    "$lsfield" "$@" -o "$tmp" >/dev/null
  else
    "$lsfield" "$@" -o "$tmp"
  fi
  mv "$tmp" "$file"
  [ -n "${gen_quiet:-}" ] || echo "generated $file"
}
