#!/usr/bin/env bash
# Makes BUILD/python-venv: a virtual environment with the pinned test requirements, and the package
# installed by `pip install .` over the module this build tree has already compiled.
#   tests/python/install.sh BUILD_DIR PYTHON
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "$1" && pwd)
python=$2
venv=$build/python-venv
pip_quiet=(--quiet --disable-pip-version-check)
if [ ! -x "$venv/bin/python" ]; then
  "$python" -m venv "$venv"
fi
"$venv/bin/python" -m pip install "${pip_quiet[@]}" -r "$src/python/requirements-test.txt"
# Build dependencies are the pinned ones just installed (no isolated download per run).
"$venv/bin/python" -m pip install "${pip_quiet[@]}" --no-build-isolation --force-reinstall --no-deps \
  -C cmake.define.LIGHTSHOP_PYTHON_PREBUILT="$build" -C build-dir="$build/pip-prebuilt" "$src"
"$venv/bin/python" -c 'import lightshop; print("lightshop", lightshop.__version__, "installed in", lightshop.__file__)'
