#!/usr/bin/env bash
# The drop-in folder (DESIGN.md, "Drop-in folder"; docs/drop-in.md): programs
# that were built against Mesa and freeglut, never against Candela, run on
# Candela unchanged with LD_LIBRARY_PATH=<prefix>/lib/candela/dropin, from an
# installed prefix that was moved after installation, in a clean environment.
# Each is run on Mesa too and the images are compared (compare_images, the
# conformance suite's verdict):
#   - OSMesa binaries linked with -lOSMesa -lGLU (conformance programs'
#     Mesa builds), Mesa's llvmpipe as the reference;
#   - a PyOpenGL program on PYOPENGL_PLATFORM=osmesa, the same;
#   - a GLUT program built with -lglut -lGLU -lGL: headless on Candela under
#     the GLUT contract, against the real freeglut and Mesa on Xvfb.
# Usage: check_dropin.sh BUILD_DIR COMPARE_IMAGES [PROGRAM|SIZE|VARIANT|CLASS ...]
set -euo pipefail
build_dir=$(cd "$1" && pwd)
compare=$2
shift 2
source_dir=$(cd "$(dirname "$0")" && pwd)
scratch=$(mktemp -d)
xvfb_pid=
cleanup() {
  [[ -n $xvfb_pid ]] && kill "$xvfb_pid" 2>/dev/null || true
  rm -rf "$scratch"
}
trap cleanup EXIT

fail() {
  echo "drop-in check: $*" >&2
  exit 1
}

cmake --install "$build_dir" --prefix "$scratch/installed" >/dev/null
mkdir "$scratch/elsewhere"
mv "$scratch/installed" "$scratch/elsewhere/prefix"
prefix=$scratch/elsewhere/prefix
dropin=$(find "$prefix" -type d -path '*/candela/dropin' | head -n 1)
[[ -n $dropin ]] || fail "no candela/dropin folder under the installed prefix"

# Every name of the contract resolves to a Candela library.
for name in libOSMesa.so libOSMesa.so.8 libGL.so.1 libGLU.so.1 libglut.so.3 libglut.so.3.12; do
  target=$(readlink -f "$dropin/$name" || true)
  [[ -f $target && $(basename "$target") == libcandela-* ]] || fail "$name -> '$target'"
done

mesa=(env -i PATH=/usr/bin:/bin HOME="$scratch" GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=1)
candela=(env -i PATH=/usr/bin:/bin HOME="$scratch" LD_LIBRARY_PATH="$dropin")

# The dynamic loader must take every GL library of PROGRAM from the folder.
expect_loaded_from_dropin() {
  local program=$1 libraries
  libraries=$("${candela[@]}" LD_TRACE_LOADED_OBJECTS=1 "$program")
  if grep -E '(OSMesa|libGL|libGLU|glut)' <<<"$libraries" | grep -v "$dropin" | grep -q .; then
    fail "$(basename "$program") loads a GL library from outside the drop-in folder:"$'\n'"$libraries"
  fi
}

expect_renderer() {
  local expected=$1 what=$2 first_line=$3
  [[ $first_line == *"$expected"* ]] || fail "$what: GL_RENDERER '$first_line', expected $expected"
}

compare_images() {
  local class=$1 reference=$2 result=$3 name=$4
  "$compare" "$class" "$reference" "$result" "$scratch/$name-failure.png" >"$scratch/$name.verdict" ||
    fail "$name differs from Mesa: $(cat "$scratch/$name.verdict")"
  echo "  $name: $(tr '\n' ' ' <"$scratch/$name.verdict")"
}

# 1. Existing OSMesa binaries.
for entry in "$@"; do
  IFS='|' read -r program size variant class <<<"$entry"
  name=$(basename "$program")
  expect_loaded_from_dropin "$program"
  "${mesa[@]}" "$program" "$scratch/$name-mesa.png" "$size" "$variant" >/dev/null
  "${candela[@]}" "$program" "$scratch/$name-candela.png" "$size" "$variant" >/dev/null
  compare_images "$class" "$scratch/$name-mesa.png" "$scratch/$name-candela.png" "$name"
done

# 2. PyOpenGL on the osmesa platform (Debian python3-opengl; pypng from
# python3-png writes the image). The system interpreter: that is where
# Debian installs them.
python=/usr/bin/python3
"$python" -c 'import OpenGL, png' 2>/dev/null ||
  fail "$python cannot import OpenGL and png: install python3-opengl python3-png (scripts/install-deps.sh)"
script=$source_dir/dropin/pyopengl_scene.py
renderer=$("${mesa[@]}" PYOPENGL_PLATFORM=osmesa "$python" "$script" "$scratch/pyopengl-mesa.png" 2>"$scratch/py.err") ||
  fail "PyOpenGL on Mesa failed: $(cat "$scratch/py.err")"
expect_renderer llvmpipe "PyOpenGL on Mesa" "$renderer"
renderer=$("${candela[@]}" PYOPENGL_PLATFORM=osmesa "$python" "$script" "$scratch/pyopengl-candela.png" 2>"$scratch/py.err") ||
  fail "PyOpenGL on Candela failed: $(cat "$scratch/py.err")"
expect_renderer Candela "PyOpenGL through the drop-in folder" "$renderer"
compare_images filled "$scratch/pyopengl-mesa.png" "$scratch/pyopengl-candela.png" pyopengl

# 3. A freeglut binary.
cc "$source_dir/dropin/freeglut_scene.c" -o "$scratch/freeglut_scene" -lglut -lGLU -lGL -lpng -lm
expect_loaded_from_dropin "$scratch/freeglut_scene"
command -v Xvfb >/dev/null || fail "Xvfb is missing: install xvfb (scripts/install-deps.sh)"
Xvfb -displayfd 3 -screen 0 320x240x24 -nolisten tcp 3>"$scratch/display" 2>"$scratch/xvfb.log" &
xvfb_pid=$!
for _ in $(seq 100); do
  [[ -s $scratch/display ]] && break
  sleep 0.1
done
[[ -s $scratch/display ]] || fail "Xvfb did not start: $(cat "$scratch/xvfb.log")"
renderer=$("${mesa[@]}" DISPLAY=":$(cat "$scratch/display")" LIBGL_ALWAYS_SOFTWARE=1 \
  FREEGLUT_SCENE_READBACK="$scratch/freeglut-mesa.png" timeout 60 "$scratch/freeglut_scene") ||
  fail "the freeglut program failed on Xvfb"
expect_renderer llvmpipe "freeglut on Xvfb" "$renderer"
renderer=$(cd "$scratch" && "${candela[@]}" CANDELA_GLUT_OUTPUT="$scratch/freeglut-candela.png" \
  timeout 60 "$scratch/freeglut_scene") || fail "the freeglut program failed on Candela"
expect_renderer Candela "freeglut binary through the drop-in folder" "$renderer"
compare_images filled "$scratch/freeglut-mesa.png" "$scratch/freeglut-candela.png" freeglut
echo "drop-in check: $# OSMesa binaries, PyOpenGL and a freeglut binary ran on Candela and match Mesa"
