#!/usr/bin/env bash
# Contact sheet of the face painting (docs/paint.md): the embedded portrait and the second portrait painted onto the
# standard face and onto a crafted face, one row each: photo as painted from, A, B, B', front and three-quarter
# renders. Needs ImageMagick (montage). Usage: scripts/paint-contact.sh OUT.png [WORKDIR]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$1"
work="${2:-$(mktemp -d)}"
second="$here/../shared/data/photos/biden_whitehouse_pd.jpg"
[ -f "$second" ] || second=/work/shared/data/photos/biden_whitehouse_pd.jpg
ff="$here/facefit"
"$ff" craft --script "$here/examples/craft/toward-sample-101.json" --out "$work/craft" >/dev/null
"$ff" paint --out "$work/astronaut-standard" >/dev/null
"$ff" paint --example "$second" --out "$work/biden-standard" >/dev/null
"$ff" paint --craft "$work/craft" --out "$work/astronaut-crafted" >/dev/null
"$ff" paint --example "$second" --craft "$work/craft" --out "$work/biden-crafted" >/dev/null
tiles=()
for row in astronaut-standard biden-standard astronaut-crafted biden-crafted; do
  d="$work/$row"
  who=${row%%-*}; face=${row##*-}
  [ "$who" = biden ] && who=Biden
  tiles+=(-label "$who: photo" "$d/a-prime.png" -label A "$d/a.png" -label "B ($face face, UV)" "$d/b.png"
          -label "B′ texture" "$d/b-prime.png" -label front "$d/front.png" -label three-quarter "$d/three-quarter.png")
done
montage "${tiles[@]}" -tile 6x4 -geometry 200x200+3+3 -background '#222' -fill '#ddd' -pointsize 12 "$out"
echo "wrote $out (work files in $work)"
