#!/usr/bin/env bash
# Installs the Debian packages Candela's build and tests need (DESIGN.md,
# "Dependencies"). Idempotent: when every package is present it does nothing.
# Usage: install-deps.sh [gallery] [bench] [lint]
set -euo pipefail

packages=(
  cmake ninja-build g++ make pkg-config   # build
  libgtest-dev libbenchmark-dev           # tests and microbenchmarks
  libpng-dev                              # PNG read/write
  libcli11-dev                            # the candela command line
  libopenexr-dev                          # .exr (linear HDR) output of the command line
  nlohmann-json3-dev                      # scene files (JSON), src/scene
  libtinyobjloader-dev                    # OBJ/MTL meshes in scenes, src/scene
  libtinygltf-dev                         # glTF 2.0 meshes in scenes, src/scene
  libgl-dev                               # Khronos GL/gl.h, the API libcandela-gl implements
  libosmesa6-dev                          # GL/osmesa.h; Mesa is the test oracle, never linked into Candela
  libglu1-mesa-dev                        # GL/glu.h, the API of Candela's GLU; Mesa's libGLU is the tests' oracle
  libglut-dev                             # GL/glut.h (freeglut's API), which libcandela-glut implements
  libfreetype-dev xfonts-base xfonts-75dpi hershey-fonts-data  # GLUT's fonts, generated at build time
  xvfb libgl1-mesa-dri                    # the real freeglut on an X server through Mesa: the GLUT oracle
  python3-opengl python3-png              # PyOpenGL on the osmesa platform: a real client of the drop-in folder
)

# `install-deps.sh gallery` adds what `make gallery` alone needs: a
# headless browser to check the contact sheet opens with every image.
# `install-deps.sh bench` adds the benchmark-only references of
# bench/raytrace_bench: Embree (the BVH compared against; the bench builds
# without it, Candela only) and POV-Ray (the Cornell box comparison).
# `install-deps.sh lint` adds clang-format and clang-tidy (`make format`,
# `make tidy`).
for argument in "$@"; do
  case "$argument" in
    gallery) packages+=(chromium) ;;
    bench) packages+=(libembree-dev povray) ;;
    lint) packages+=(clang-format clang-tidy) ;;
    *) echo "install-deps: unknown argument $argument (expected gallery, bench or lint)" >&2; exit 2 ;;
  esac
done

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$package")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

if [[ $(id -u) -eq 0 ]]; then
  sudo=()
elif command -v sudo >/dev/null 2>&1; then
  sudo=(sudo)
else
  echo "install-deps: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}" >&2
"${sudo[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
