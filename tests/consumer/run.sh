#!/usr/bin/env bash
# Installs gouge from the build tree into a scratch prefix, then configures,
# builds and runs the consumer project against it with find_package(gouge).
set -eu
build="$1"; src="$2"
work="$build/consumer-test"
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$src" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/consumer"
