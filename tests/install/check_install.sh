#!/usr/bin/env bash
# Installs the build into a scratch prefix and builds a consumer program
# against it twice: with pkg-config and with CMake's find_package.
set -euo pipefail
build_dir=$1
source_dir=$(cd "$(dirname "$0")" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

cmake --install "$build_dir" --prefix "$scratch/prefix" >/dev/null
libdir=$(find "$scratch/prefix" -name candela.pc -printf '%h\n' | head -n 1)
export PKG_CONFIG_PATH="$libdir"
export LD_LIBRARY_PATH="$scratch/prefix/lib:$scratch/prefix/lib64:$(dirname "$libdir")"

c++ "$source_dir/consumer/main.cpp" -o "$scratch/consumer_pc" $(pkg-config --cflags --libs candela)
"$scratch/consumer_pc" "$scratch/pc.png"
test -s "$scratch/pc.png"

cc "$source_dir/consumer/osmesa_main.c" -o "$scratch/osmesa_pc" $(pkg-config --cflags --libs candela-gl)
"$scratch/osmesa_pc"

# A GLUT program, built with candela-glut, renders its window to PNG.
cc "$source_dir/consumer/glut_main.c" -o "$scratch/glut_pc" $(pkg-config --cflags --libs candela-glut)
(cd "$scratch" && CANDELA_GLUT_OUTPUT="$scratch/glut.png" ./glut_pc)
test -s "$scratch/glut.png"

cmake -S "$source_dir/consumer" -B "$scratch/consumer_build" -G Ninja \
  -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
cmake --build "$scratch/consumer_build" >/dev/null
"$scratch/consumer_build/consumer" "$scratch/cmake.png"
test -s "$scratch/cmake.png"
echo "install check: pkg-config (candela, candela-gl, candela-glut) and find_package consumers built and ran"
