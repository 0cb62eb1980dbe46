#!/usr/bin/env bash
# Contact sheet of the face painting (docs/paint.md): the embedded portrait and the second portrait painted onto the
# standard face and onto two crafted faces (examples/craft/longer-nose.json, wider-mouth.json), one row each: photo as
# painted from, A, B, |B − B(standard)| (auto-levelled), B', front and three-quarter renders.
# Needs ImageMagick (montage, convert). Usage: scripts/paint-contact.sh OUT.png [WORKDIR]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$1"
work="${2:-$(mktemp -d)}"
second="$here/../shared/data/photos/biden_whitehouse_pd.jpg"
[ -f "$second" ] || second=/work/shared/data/photos/biden_whitehouse_pd.jpg
ff="$here/facefit"
for c in longer-nose wider-mouth; do
  "$ff" craft --script "$here/examples/craft/$c.json" --no-render --out "$work/craft-$c" >/dev/null
done
for face in standard longer-nose wider-mouth; do
  craft=(); [ "$face" = standard ] || craft=(--craft "$work/craft-$face")
  "$ff" paint "${craft[@]}" --out "$work/astronaut-$face" >/dev/null
  "$ff" paint --example "$second" "${craft[@]}" --out "$work/Biden-$face" >/dev/null
done
tiles=()
for face in standard longer-nose wider-mouth; do
  for who in astronaut Biden; do
    d="$work/$who-$face"
    if [ "$face" = standard ]; then
      convert -size 512x512 xc:black "$d/b-diff.png"; label="standard face"
    else
      convert "$work/$who-standard/b.png" "$d/b.png" -compose difference -composite -auto-level "$d/b-diff.png"
      label="crafted: ${face/-/ }"
    fi
    tiles+=(-label "$who: photo" "$d/a-prime.png" -label A "$d/a.png" -label "B, $label" "$d/b.png"
            -label "|B − B(standard)|" "$d/b-diff.png" -label "B′ texture" "$d/b-prime.png"
            -label front "$d/front.png" -label three-quarter "$d/three-quarter.png")
  done
done
montage "${tiles[@]}" -tile 7x6 -geometry 200x200+2+2 -background '#222' -fill '#ddd' -pointsize 13 -depth 8 "$out"
echo "wrote $out (work files in $work)"
