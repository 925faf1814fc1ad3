#!/usr/bin/env bash
# Installs gouge from the build tree into a scratch prefix, then configures,
# builds and runs the consumer project against it with find_package(gouge):
# its own program and the README's example program (extracted from README.md).
set -eu
build="$1"; src="$2"; readme="$3"
work="$build/consumer-test"
rm -rf "$work"
mkdir -p "$work"
sed -n '/<!-- readme-example: begin -->/,/<!-- readme-example: end -->/p' "$readme" | sed '1,2d;$d' | sed '$d' \
  > "$work/readme_example.cpp"
grep -q "int main" "$work/readme_example.cpp" || { echo "no example program between the README's markers"; exit 1; }
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$src" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
  -DREADME_EXAMPLE="$work/readme_example.cpp" >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/consumer"
"$work/build/readme-example"
