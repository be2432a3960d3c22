#!/usr/bin/env bash
# Builds the browser playground as a static site into build/web/ (docs/web.md): the compiler in
# WebAssembly (web/wasm, Emscripten), the page type-checked by tsc (strict, web/tsconfig.json,
# against the module's declarations the wasm build generates) and bundled by esbuild (npm
# packages pinned by web/package-lock.json), and the examples with small light fields made by
# lsfield. A type error stops the build.
# Needs the native build for lsfield (scripts/build.sh). Serve with:
#   python3 -m http.server -d build/web 8000     then open http://localhost:8000/
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
out=${WEB_OUT:-build/web}
wasm=${WASM_BUILD:-build/wasm}
lsfield=${LSFIELD:-build/lsfield-cli/lsfield}
if [ ! -x "$lsfield" ]; then
  echo "web.sh: $lsfield not found: run scripts/build.sh first" >&2
  exit 2
fi

# 1. The WebAssembly module. Debian's Emscripten runs its JavaScript optimiser with the system
#    Node.js, which finds Debian's acorn package only through NODE_PATH.
export NODE_PATH=/usr/share/nodejs
if [ ! -f "$wasm/build.ninja" ]; then
  emcmake cmake -S web/wasm -B "$wasm" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$wasm" --parallel 2

# 2. npm packages, exactly as the lockfile pins them (again only when the lockfile changed).
stamp=web/node_modules/.lightshop-lock
if [ ! -f "$stamp" ] || ! cmp -s web/package-lock.json "$stamp"; then
  (cd web && npm ci --no-audit --no-fund --loglevel=error)
  cp web/package-lock.json "$stamp"
fi

# 3. The type check: web/tsconfig.json, with the module's declarations from this wasm build
#    (lightshop.d.ts, written by web/wasm/types.cpp from the C++ declarations).
root=$PWD
cat > "$wasm/tsconfig.json" <<EOF
{
  "extends": "$root/web/tsconfig.json",
  "compilerOptions": { "paths": { "lightshop-wasm": ["./lightshop.d.ts"] } },
  "include": ["$root/web/src/**/*.ts"]
}
EOF
web/node_modules/.bin/tsc -p "$wasm/tsconfig.json"

# 4. The page.
mkdir -p "$out"
web/node_modules/.bin/esbuild web/src/page.ts --bundle --format=esm --minify --sourcemap \
  --target=chrome110,firefox115,safari16 --outfile="$out/page.js" --log-level=warning
cp web/index.html web/style.css "$wasm/lightshop.mjs" "$wasm/lightshop.wasm" "$out/"

# 5. The examples: the programs and scenes of examples/, on light fields small enough to ship
#    (a few MB in all). A light field is made once; delete build/web/examples to remake them.
ex="$out/examples"
gen_quiet=1
source scripts/lib/gen-lightfield.sh
gen "$ex/refocus/data/cards.lsf" synth refocus --views 8x8 --size 128x128 --samples 2 --encoding bc3 --fast
gen "$ex/toy/data/statue.lsf" synth statue --views 9x9 --size 128x128 --samples 2 --encoding bc3 --fast
gen "$ex/toy/data/flower.lsf" synth flower --views 9x9 --size 64x64 --samples 2 --encoding rgba8
gen "$ex/toy/data/highlight.lsf" synth highlight --views 9x9 --size 128x128 --samples 2 --encoding bc3 --fast
gen "$ex/toy/data/glass_ball.lsf" warp sphere --center 0,0.05,-0.45 --radius 0.28 --ior 1.3 --views 6x6 --size 64x64
index="["
sep=""
for entry in "toy|Figure 3: the toy scene" "refocus|Refocusing (§7.2)" "multifocal|Multi-focal composite (§7.2)" \
             "relight|Relighting (§7.1)" "warp|A procedural warp (§7.1)" \
             "all-in-focus|All in focus (depth)"; do
  id=${entry%%|*}
  title=${entry#*|}
  # The program named as its folder (refocus/refocus.lsl), else the first.
  program="$id.lsl"
  [ -e "examples/$id/$program" ] || program=$(cd "examples/$id" && ls *.lsl | head -1)
  mkdir -p "$ex/$id"
  cp "examples/$id/$program" "examples/$id/scene.toml" "$ex/$id/"
  index+="$sep{\"id\":\"$id\",\"title\":\"$title\",\"program\":\"$program\",\"scene\":\"scene.toml\"}"
  sep=","
done
echo "$index]" > "$ex/index.json"
echo "web.sh: the site is in $out ($(du -sh "$out" | cut -f1); examples $(du -sh "$ex" | cut -f1)); serve it with: python3 -m http.server -d $out 8000"
