#!/usr/bin/env bash
# The gallery without the browser (which `make gallery` adds): every program
# of the manifest runs, writes a PNG, and has a card in index.html that
# shows its image and links its source.
#   check_gallery.sh MANIFEST OUTDIR
set -euo pipefail
manifest=$1
out=$2
rm -rf "$out"
"$(dirname "$0")/../../scripts/make-gallery.sh" "$manifest" "$out" --no-browser >/dev/null
programs=0
while IFS=$'\t' read -r kind name program source frames keys; do
  [[ -n $kind ]] || continue
  programs=$((programs + 1))
  [[ $(head -c 8 "$out/$name.png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] ||
    { echo "$name.png is not a PNG" >&2; exit 1; }
  grep -q "<img src=\"$name.png\"" "$out/index.html" || { echo "no image card for $name" >&2; exit 1; }
  grep -q "href=\"file://[^\"]*/$source\"" "$out/index.html" || { echo "no source link for $name" >&2; exit 1; }
done <"$manifest"
[[ $programs -ge 28 ]] || { echo "only $programs programs in $manifest" >&2; exit 1; }
[[ $(grep -c "<figure>" "$out/index.html") == "$programs" ]] || { echo "card count differs" >&2; exit 1; }
echo "gallery: $programs programs, every image and source linked"
