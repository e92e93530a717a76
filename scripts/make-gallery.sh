#!/usr/bin/env bash
# Renders every example program into a gallery directory with an index.html
# contact sheet (image, program name, link to its source), then checks in
# headless Chromium that the page opens with every image loaded.
#
#   scripts/make-gallery.sh MANIFEST OUTDIR [--no-browser]
#
# MANIFEST is build/examples/gallery_programs.tsv (examples/CMakeLists.txt):
# kind (osmesa, glut, scene), name, executable, source, frames (scene: extra
# arguments), keys, tab-separated. Exit status
# 0 when every program ran and (without --no-browser) every image loaded.
set -euo pipefail

manifest=$1
out=$2
browser_check=1
[[ ${3:-} == --no-browser ]] && browser_check=0
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
out=$(cd "$out" && pwd)

cards=""
count=0
while IFS=$'\t' read -r kind name program source frames keys; do
  [[ -n $kind ]] || continue
  image="$out/$name.png"
  rm -f "$image"
  if [[ $keys == - ]]; then keys=""; fi
  case $kind in
    osmesa) "$program" "$image" >/dev/null ;;
    glut)
      (cd "$out" && CANDELA_GLUT_FRAMES=$frames CANDELA_GLUT_KEYS=$keys \
        CANDELA_GLUT_OUTPUT="$image" "$program" >/dev/null)
      ;;
    scene)
      args=()
      [[ $frames == - ]] || read -r -a args <<<"$frames"
      scene_file=()
      [[ $source == *.json ]] && scene_file=("$root/$source")
      "$program" render "${scene_file[@]}" "${args[@]}" -o "$image" 2>/dev/null
      ;;
    *) echo "make-gallery: $manifest: unknown kind '$kind'" >&2; exit 2 ;;
  esac
  [[ -s $image ]] || { echo "make-gallery: $name wrote no image" >&2; exit 1; }
  echo "gallery image: $image"
  if [[ $kind == scene ]]; then
    detail="candela render$([[ $frames == - ]] || echo " $frames")"
  else
    detail="$frames frame$([[ $frames == 1 ]] || echo s)${keys:+, keys $keys}"
  fi
  cards+="<figure><a href=\"$name.png\"><img src=\"$name.png\" alt=\"$name\"></a>"
  cards+="<figcaption><a href=\"file://$root/$source\">$name</a><small>$detail</small></figcaption></figure>"$'\n'
  count=$((count + 1))
done <"$manifest"

# The page sets data-loaded on <body> once every image has loaded (or
# data-failed naming the ones that did not): what the browser check reads.
cat >"$out/index.html.tmp" <<EOF
<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>Candela gallery</title>
<style>
body { font-family: sans-serif; background: #1c1c22; color: #ddd; margin: 1.5em; }
main { display: grid; grid-template-columns: repeat(auto-fill, minmax(260px, 1fr)); gap: 1em; }
figure { margin: 0; background: #2a2a33; padding: 0.5em; border-radius: 4px; }
img { width: 100%; image-rendering: pixelated; display: block; }
figcaption { margin-top: 0.4em; display: flex; justify-content: space-between; }
a { color: #8cf; } small { color: #999; }
</style>
</head>
<body>
<h1>Candela gallery</h1>
<p>$count programs from <code>examples/</code>, rendered by Candela with no GPU and no display
(<code>make gallery</code>). Each links to its source.</p>
<main>
$cards</main>
<script>
window.addEventListener("load", () => {
  const images = [...document.images];
  const failed = images.filter((i) => !(i.complete && i.naturalWidth > 0)).map((i) => i.alt);
  document.body.dataset[failed.length ? "failed" : "loaded"] =
      failed.length ? failed.join(",") : String(images.length);
});
</script>
</body>
</html>
EOF
mv "$out/index.html.tmp" "$out/index.html"
echo "gallery index: $out/index.html"

[[ $browser_check == 1 ]] || exit 0
chromium=$(command -v chromium || command -v chromium-headless-shell || true)
if [[ -z $chromium ]]; then
  echo "make-gallery: chromium is missing (scripts/install-deps.sh gallery installs it)" >&2
  exit 1
fi
dom=$("$chromium" --headless --no-sandbox --disable-gpu --allow-file-access-from-files \
  --virtual-time-budget=10000 --dump-dom "file://$out/index.html" 2>/dev/null)
if ! grep -q "data-loaded=\"$count\"" <<<"$dom"; then
  failed=$(grep -o 'data-failed="[^"]*"' <<<"$dom" || echo "no load event")
  echo "make-gallery: headless Chromium did not load every image: $failed" >&2
  exit 1
fi
echo "gallery check: headless Chromium loaded all $count images"
