#!/usr/bin/env bash
# shared_build.sh DIR -- configures and builds cdt3 with BUILD_SHARED_LIBS=ON
# and without tests or peers into DIR (incremental): the build the shared
# install test and the Python package test use.
set -euo pipefail
dir=$1
cmake -S "$CDT3_SRC" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=ON -DCDT3_TESTS=OFF \
  -DCDT3_PEERS=OFF -DCDT3_WERROR=ON > "$dir.configure.log" 2>&1 || { cat "$dir.configure.log"; exit 1; }
cmake --build "$dir" -j 2 > "$dir.build.log" 2>&1 || { tail -50 "$dir.build.log"; exit 1; }
echo "built $dir"
