#!/usr/bin/env bash
# Installed is what users get (DESIGN.md, "Build and install"): installs the
# build into a scratch prefix, moves the prefix elsewhere, and from there, in
# a clean environment (env -i, no LD_LIBRARY_PATH), runs the installed
# command and builds and runs consumers with pkg-config (candela, candela-gl,
# candela-glut) and with CMake's find_package (all three libraries). Every
# installed ELF file must carry a relative RUNPATH and no build-tree path.
# Usage: check_install.sh BUILD_DIR
set -euo pipefail
build_dir=$(cd "$1" && pwd)
source_dir=$(cd "$(dirname "$0")" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

cmake --install "$build_dir" --prefix "$scratch/installed" >/dev/null
mkdir "$scratch/elsewhere"
mv "$scratch/installed" "$scratch/elsewhere/prefix"
prefix=$scratch/elsewhere/prefix
pcdir=$(find "$prefix" -name candela.pc -printf '%h\n' | head -n 1)
clean=(env -i PATH=/usr/local/bin:/usr/bin:/bin HOME="$scratch")

fail() {
  echo "install check: $*" >&2
  exit 1
}

# Relative RUNPATHs only: a path into the build tree or the first prefix
# would work here by accident and nowhere else.
elf_count=0
while IFS= read -r -d '' file; do
  [[ $(head -c 4 "$file" | od -An -c | tr -d ' ') == 177ELF ]] || continue
  elf_count=$((elf_count + 1))
  runpath=$(readelf -d "$file" | sed -n 's/.*(RUNPATH).*\[\(.*\)\]/\1/p')
  [[ $runpath == '$ORIGIN'* ]] || fail "$file: RUNPATH '$runpath' is not relative to \$ORIGIN"
  [[ $runpath != *"$build_dir"* && $runpath != *"$scratch"* ]] || fail "$file: RUNPATH $runpath"
  if readelf -d "$file" | grep -q '(RPATH)'; then fail "$file has a DT_RPATH"; fi
done < <(find "$prefix" -type f -print0)
((elf_count >= 4)) || fail "only $elf_count ELF files installed under $prefix"

# The installed command renders the default scene.
"${clean[@]}" "$prefix/bin/candela" render --size 64x48 -o "$scratch/cli.png" >/dev/null
test -s "$scratch/cli.png" || fail "bin/candela wrote no image"

pkg() { "${clean[@]}" PKG_CONFIG_PATH="$pcdir" pkg-config "$@"; }

c++ "$source_dir/consumer/main.cpp" -o "$scratch/consumer_pc" $(pkg --cflags --libs candela)
"${clean[@]}" "$scratch/consumer_pc" "$scratch/pc.png"
test -s "$scratch/pc.png" || fail "the candela consumer wrote no image"

cc "$source_dir/consumer/osmesa_main.c" -o "$scratch/osmesa_pc" $(pkg --cflags --libs candela-gl)
"${clean[@]}" "$scratch/osmesa_pc"

# A GLUT program, built with candela-glut, renders its window to PNG.
cc "$source_dir/consumer/glut_main.c" -o "$scratch/glut_pc" $(pkg --cflags --libs candela-glut)
(cd "$scratch" && "${clean[@]}" CANDELA_GLUT_OUTPUT="$scratch/glut.png" ./glut_pc)
test -s "$scratch/glut.png" || fail "the GLUT consumer wrote no image"

"${clean[@]}" cmake -S "$source_dir/consumer" -B "$scratch/consumer_build" -G Ninja \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
"${clean[@]}" cmake --build "$scratch/consumer_build" >/dev/null
"${clean[@]}" "$scratch/consumer_build/consumer" "$scratch/cmake.png"
test -s "$scratch/cmake.png" || fail "the find_package consumer wrote no image"
"${clean[@]}" "$scratch/consumer_build/osmesa_consumer"
(cd "$scratch" && "${clean[@]}" CANDELA_GLUT_OUTPUT="$scratch/cmake_glut.png" \
  "$scratch/consumer_build/glut_consumer")
test -s "$scratch/cmake_glut.png" || fail "the find_package GLUT consumer wrote no image"
echo "install check: moved prefix, env -i: candela, $elf_count ELF files with relative RUNPATHs," \
  "pkg-config (candela, candela-gl, candela-glut) and find_package consumers built and ran"
