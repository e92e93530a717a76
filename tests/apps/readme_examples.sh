#!/usr/bin/env bash
# Runs the command examples of README.md, so that the README cannot drift
# from the program: every `build/apps/candela/candela …` line of its ```sh
# blocks, with build/ replaced by the build directory, and the GLUT example
# (`cc … candela-glut` and the line that runs the program), built with
# pkg-config against the build installed into a scratch prefix. Each runs
# in a scratch directory holding a link to examples/ (the README's paths are
# from the top of the repository) and the input images the examples read;
# each must exit 0 and write every file it names, as a readable image.
#
# usage: readme_examples.sh SOURCE_DIR BUILD_DIR GLUT(on|off)
#   GLUT off skips the GLUT example (sanitizer builds: a plain cc program
#   cannot load instrumented libraries).
set -euo pipefail
source_dir=$1
build_dir=$(cd "$2" && pwd)
glut=$3
candela=$build_dir/apps/candela/candela
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failures=0

fail() {
  echo "readme_examples: FAIL: $*" >&2
  failures=$((failures + 1))
}

# The lines of README.md's ```sh blocks, one per line.
mapfile -t lines < <(awk '/^```sh$/ {inside = 1; next} /^```/ {inside = 0} inside' \
  "$source_dir/README.md")

# A readable image: PNGs decode (candela compare reads both sides), the
# other formats start with their magic numbers.
check_image() {
  local file=$1 example=$2
  if [[ ! -s $file ]]; then
    fail "'$example' did not write $file"
    return
  fi
  case $file in
    *.png) "$candela" compare "$file" "$file" >/dev/null 2>&1 || fail "$file (from '$example') is not a readable PNG" ;;
    *.ppm) [[ $(head -c 2 "$file") == P6 ]] || fail "$file (from '$example') is not a PPM" ;;
    *.pfm) [[ $(head -c 2 "$file") == PF ]] || fail "$file (from '$example') is not a PFM" ;;
    *.exr) [[ $(od -An -tx1 -N4 "$file" | tr -d ' ') == 762f3101 ]] || fail "$file (from '$example') is not OpenEXR" ;;
    *) fail "$file (from '$example'): no check for this format" ;;
  esac
}

# The files a candela command line writes: what follows -o/--output and
# --heatmap, else the subcommand's default (render: candela.png, explain
# PAGE: PAGE.png); --list writes nothing.
outputs_of() {
  local -a words
  read -r -a words <<<"$1"
  local named=() i
  for ((i = 1; i < ${#words[@]}; ++i)); do
    case ${words[i]} in
      -o | --output | --heatmap) named+=("${words[i + 1]}") ;;
    esac
  done
  if ((${#named[@]} == 0)); then
    case ${words[1]:-} in
      render) named+=(candela.png) ;;
      explain) [[ ${words[2]:-} == -* ]] || named+=("${words[2]}.png") ;;
    esac
  fi
  ((${#named[@]} == 0)) || printf '%s\n' "${named[@]}"
}

# The inputs an example reads that the test makes first: compare's images.
make_inputs() {
  local -a words
  read -r -a words <<<"$1"
  [[ ${words[1]:-} == compare ]] || return 0
  local image
  for image in "${words[2]}" "${words[3]}"; do
    [[ -e $image ]] && continue
    "$candela" render --size 64x40 -o "$image" 2>/dev/null
  done
}

cd "$scratch"
ln -s "$source_dir/examples" examples
candela_examples=0
for line in "${lines[@]}"; do
  [[ $line == build/apps/candela/candela* ]] || continue
  command=${line%%#*}  # the comment after the command is not part of it
  command=$build_dir/${command#build/}
  [[ -x $candela ]] || { fail "README runs build/apps/candela/candela, which the build does not have"; break; }
  candela_examples=$((candela_examples + 1))
  make_inputs "${command#"$build_dir"/apps/candela/}"
  mapfile -t outputs < <(outputs_of "${command#"$build_dir"/apps/candela/}")
  rm -f "${outputs[@]}"
  status=0
  bash -c "$command" >"$scratch/out.txt" 2>"$scratch/err.txt" || status=$?
  if ((status != 0)); then
    fail "'$line' exited $status: $(cat "$scratch/err.txt")"
    continue
  fi
  for output in "${outputs[@]}"; do check_image "$output" "$line"; done
  echo "readme_examples: ok: $line"
done
((candela_examples >= 1)) || fail "no build/apps/candela/candela examples found in README.md"

# The GLUT example: the cc line and the line after it that runs the program.
glut_examples=0
for ((i = 0; i < ${#lines[@]}; ++i)); do
  [[ ${lines[i]} == cc\ *candela-glut* ]] || continue
  glut_examples=$((glut_examples + 1))
  [[ $glut == on ]] || { echo "readme_examples: GLUT example skipped ($glut)"; continue; }
  build_line=${lines[i]}
  run_line=${lines[i + 1]:-}
  source_file=$(awk '{print $2}' <<<"$build_line")
  [[ -f $source_dir/$source_file ]] || { fail "the GLUT example builds $source_file, which the repository does not have"; continue; }
  if [[ ! -d $scratch/prefix ]]; then
    cmake --install "$build_dir" --prefix "$scratch/prefix" >/dev/null ||
      { fail "cannot install the build to build the GLUT example (build every target first)"; continue; }
  fi
  pkgconfig=$(dirname "$(find "$scratch/prefix" -name candela-glut.pc | head -n 1)")
  if ! PKG_CONFIG_PATH=$pkgconfig bash -c "$build_line" >"$scratch/out.txt" 2>"$scratch/err.txt"; then
    fail "'$build_line' failed: $(cat "$scratch/err.txt")"
    continue
  fi
  frames=$(sed -n "s/.*CANDELA_GLUT_FRAMES=\([0-9]*\).*/\1/p" <<<"$run_line")
  pattern=$(sed -n "s/.*CANDELA_GLUT_OUTPUT='\([^']*\)'.*/\1/p" <<<"$run_line")
  [[ -n $pattern ]] || { fail "the GLUT example's run line names no CANDELA_GLUT_OUTPUT: '$run_line'"; continue; }
  if ! bash -c "$run_line" >"$scratch/out.txt" 2>"$scratch/err.txt"; then
    fail "'$run_line' failed: $(cat "$scratch/err.txt")"
    continue
  fi
  if [[ $pattern == *%*d* ]]; then
    # One file per frame, numbered from 0 (docs/glut.md).
    for ((frame = 0; frame < ${frames:-1}; ++frame)); do
      # shellcheck disable=SC2059  # the pattern is the README's printf format
      check_image "$(printf "$pattern" "$frame")" "$run_line"
    done
  else
    check_image "$pattern" "$run_line"
  fi
  echo "readme_examples: ok: $build_line"
  echo "readme_examples: ok: $run_line"
done
((glut_examples >= 1)) || fail "no GLUT example (cc … candela-glut) found in README.md"

((failures == 0)) || { echo "readme_examples: $failures failure(s)" >&2; exit 1; }
echo "readme_examples: $candela_examples candela examples and $glut_examples GLUT example(s) passed (GLUT: $glut)"
