#!/usr/bin/env bash
# run.sh -- installs the Python package as a user does, offline, into a fresh
# virtual environment (Debian's python3: --system-site-packages for numpy,
# meshio and pytest; Debian 12's pip refuses system-wide installs, PEP 668),
# then runs its pytest suite on the installed copy from another folder.
# CDT3_PY_BUILD (default $CDT3_BUILD/shared-build): the BUILD_SHARED_LIBS=ON
# build setup.py reuses.
set -euo pipefail
py=/usr/bin/python3
src=${CDT3_SRC:?CDT3_SRC is not set}
build=${CDT3_PY_BUILD:-${CDT3_BUILD:?CDT3_BUILD is not set}/shared-build}
for m in venv pytest numpy meshio setuptools; do
  "$py" -c "import $m" 2>/dev/null || { echo "FAIL: Debian's python3 lacks $m (scripts/deps installs it)"; exit 1; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"; rm -rf "$src/python/build" "$src/python/cdt3.egg-info"' EXIT
"$py" -m venv --system-site-packages "$tmp/env"
# exactly the README's command, with the build to reuse
(cd "$src" && CDT3_CMAKE_BUILD_DIR=$build "$tmp/env/bin/pip" install --no-index ./python) > "$tmp/pip.log" 2>&1 \
  || { cat "$tmp/pip.log"; echo "FAIL: pip install ./python"; exit 1; }
tail -1 "$tmp/pip.log"
cd "$tmp"
"$tmp/env/bin/python" -c "import cdt3, sys; print('import cdt3:', cdt3.__file__)"
CDT3_SRC=$src "$tmp/env/bin/python" -m pytest -q -p no:cacheprovider "$src/python/tests"
