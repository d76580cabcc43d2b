#!/usr/bin/env bash
# Reproduces resources/models/ball_cascade.yaml, the ball model every pipeline uses out of the box:
# renders six training recordings (seeds 1001-1006, 400 frames each, all four lightings; motion
# blur on all but 1002 and 1005; 1004-1006 with the renderer's wide variety of fields, lines, light,
# lenses and robots), harvests every second frame's balls (positives) and its ball
# candidates that are no ball (negatives), adds the nine augmented versions of each positive, and
# trains the cascade with 60 weak classifiers (train-ball's default is the paper's 20; the shipped model has
# more data and stumps than the 400/700 of the paper's set: docs/results.md, "Ball") and stages that
# pass at most half of their negatives (the model was chosen and reported with that; train-ball's
# default is now 0.2).
# Usage: scripts/train_ball_model.sh [WORK_DIR [MODEL]]   (SV_CLI: the soccer-vision-cli to use)
# The recordings used for reporting the ball's figures are other seeds (docs/results.md).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cli=${SV_CLI:-$root/build/app/soccer-vision-cli}
work=${1:-$(mktemp -d)}
model=${2:-$root/resources/models/ball_cascade.yaml}
mkdir -p "$work"
for seed in 1001 1002 1003 1004 1005 1006; do
  blur=--blur
  [ "$seed" = 1002 ] || [ "$seed" = 1005 ] && blur=
  variety=none
  [ "$seed" -ge 1004 ] && variety=wide
  [ -f "$work/t$seed/recording.json" ] || "$cli" synth --out "$work/t$seed" --frames 400 --seed "$seed" --variety "$variety" $blur
done
rm -rf "$work/set"
for seed in 1001 1002 1003 1004 1005 1006; do
  "$cli" samples harvest "$work/t$seed" --out "$work/set" --every 2 --quiet
done
"$cli" samples augment "$work/set"
"$cli" train-ball "$work/set" --out "$model" --weak 60 --max-false-alarm 0.5
