#!/usr/bin/env bash
# Runs the validation protocol of docs/evaluation.md ("Validation protocol") and prints one
# markdown table: the held-out seeds' rendered recordings (wide scene variety, a third of the
# frames blurred, and no variety for comparison), overall and per lighting, then the real frames.
# Usage: scripts/validate.sh [--quick] [--config FILE] [WORK_DIR]
#   --quick        40 frames per recording (20 blurred) and the first held-out seed only
#   --config FILE  pipeline config for the rendered recordings (default: built-in defaults)
#   WORK_DIR       where the recordings and detections go (kept; default: a new temporary folder)
# Environment: SV_BUILD_DIR (default build): the CLI is $SV_BUILD_DIR/app/soccer-vision-cli.
# Held-out seeds only: never choose a parameter from this script's output (docs/evaluation.md).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SV_BUILD_DIR:-build}
case "$build" in /*) ;; *) build=$root/$build ;; esac
cli=$build/app/soccer-vision-cli
if [ ! -x "$cli" ]; then
  echo "validate.sh: $cli not found: build first (scripts/build.sh) or set SV_BUILD_DIR" >&2
  exit 2
fi

quick=0
config=()
work=
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --config) shift; [ $# -gt 0 ] || { echo "validate.sh: --config needs a FILE" >&2; exit 2; }; config=(--config "$1") ;;
    -h|--help) sed -n '2,10p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "validate.sh: unknown option $1" >&2; exit 2 ;;
    *) work=$1 ;;
  esac
  shift
done

# The protocol's seeds (docs/evaluation.md). Report seeds are never used to choose anything.
held_out_seeds=(3001 3002 3003)
frames=400
if [ "$quick" = 1 ]; then
  held_out_seeds=(3001)
  frames=40
fi
blurred_frames=$((frames / 2))
work=${work:-$(mktemp -d)}
mkdir -p "$work"
echo "validate.sh: work folder $work; seeds ${held_out_seeds[*]}; $frames frames (+ $blurred_frames blurred) per seed" >&2

# synth with --variety V, or without it (with a clear message, once) when this build's synth does
# not take the option yet.
variety_ok=
render() {  # render OUT SEED FRAMES VARIETY [--blur]
  local out=$1 seed=$2 n=$3 variety=$4
  shift 4
  if [ -f "$out/recording.json" ]; then return 0; fi
  if [ -z "$variety_ok" ]; then
    local probe
    probe=$("$cli" synth --help 2>&1 || true)
    if grep -q -- "--variety" <<<"$probe"; then variety_ok=1; else variety_ok=0; fi
    if [ "$variety_ok" = 0 ]; then
      echo "validate.sh: this soccer-vision-cli's synth has no --variety option (it predates it):" \
           "rendering every recording with synth's one scene variety; the 'none' rows then equal the others" >&2
    fi
  fi
  local args=(synth --out "$out" --frames "$n" --seed "$seed" "$@")
  [ "$variety_ok" = 1 ] && args+=(--variety "$variety")
  if ! "$cli" "${args[@]}" >/dev/null; then
    echo "validate.sh: synth failed for $out" >&2
    exit 1
  fi
}

detect_and_evaluate() {  # REC -> REC/evaluation.json
  local rec=$1
  [ -f "$rec/evaluation.json" ] && return 0
  "$cli" detect "$rec" --out "$rec/detections.jsonl" --quiet "${config[@]}"
  "$cli" evaluate "$rec" --detections "$rec/detections.jsonl" --json >"$rec/evaluation.json"
}

for seed in "${held_out_seeds[@]}"; do
  render "$work/s$seed-wide" "$seed" "$frames" wide
  render "$work/s$seed-wide-blur" "$seed" "$blurred_frames" wide --blur
  render "$work/s$seed-none" "$seed" "$frames" none
  for v in wide wide-blur none; do detect_and_evaluate "$work/s$seed-$v"; done
done

# The real frames (skipped with a message when the shared data is not there).
real=$root/../shared/data/real
[ -d "$real" ] || real=/work/shared/data/real
if [ -d "$real/bitbots-yoeo/data/custom" ]; then
  "$cli" score-real --dataset bitbots --config "$root/resources/configs/bitbots_yoeo.yaml" --json \
    "$real/bitbots-yoeo/data/custom" >"$work/real-bitbots.json"
else
  echo "validate.sh: no Bit-Bots frames at $real/bitbots-yoeo/data/custom: real rows skipped" >&2
fi
if [ -d "$real/robocup-ml-msl" ]; then
  "$cli" score-real --dataset msl --config "$root/resources/configs/robocup_ml_msl.yaml" --json \
    "$real/robocup-ml-msl" >"$work/real-msl.json"
else
  echo "validate.sh: no MSL frames at $real/robocup-ml-msl: real rows skipped" >&2
fi

python3 - "$work" "$frames" "${held_out_seeds[@]}" <<'PY'
import json, os, sys
work, frames, seeds = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
features = ["field_boundary", "ball", "field_lines", "centre_circle", "goal_posts", "robots"]
titles = ["Field boundary", "Ball", "Field lines", "Centre circle", "Goal posts", "Robots"]
keys = ["instances", "found", "false_positives", "frames"]

def add(total, s):
    for k in keys:
        total[k] = total.get(k, 0) + s.get(k, 0)

def cell(s):
    if not s.get("instances"):
        return "– / %d / 0" % s.get("false_positives", 0)
    return "%.1f %% / %d / %d" % (100.0 * s["found"] / s["instances"], s["false_positives"], s["frames"])

variants = [("wide", "wide variety"), ("wide-blur", "wide variety, blurred"), ("none", "no variety")]
lightings = ["all", "normal", "poor", "natural", "dark"]
print("Held-out seeds %s; %d frames per seed and variety (%d blurred); success / false positives / frames counted\n"
      % (", ".join(seeds), frames, frames // 2))
print("| recordings | lighting | " + " | ".join(titles) + " |")
print("|---|---|" + "---|" * len(titles))
for v, name in variants:
    sums = {l: {f: {} for f in features} for l in lightings}
    for seed in seeds:
        with open(os.path.join(work, "s%s-%s" % (seed, v), "evaluation.json")) as fh:
            e = json.load(fh)
        for f in features:
            add(sums["all"][f], e["features"][f])
            for l in lightings[1:]:
                if l in e.get("by_lighting", {}):
                    add(sums[l][f], e["by_lighting"][l][f])
    for l in lightings:
        print("| %s | %s | %s |" % (name, l, " | ".join(cell(sums[l][f]) for f in features)))

def box(s):
    if not s["labelled"]:
        return "– / %d" % s["false"]
    return "%d of %d / %d of %d false" % (s["found"], s["labelled"], s["false"], s["detections"])

for name, file in [("real: Bit-Bots", "real-bitbots.json"), ("real: MSL", "real-msl.json")]:
    path = os.path.join(work, file)
    if not os.path.exists(path):
        continue
    with open(path) as fh:
        r = json.load(fh)
    fb = r["field_boundary"]
    if fb["with_mask"]:
        boundary = "%d of %d (mean IoU %.3f) / %d" % (fb["found"], fb["with_mask"], fb["mean_iou"], fb["false"])
    else:
        boundary = "objects inside: %d of %d" % (fb["objects_inside"], fb["objects"])
    lines = r["field_lines"]
    if not lines["frames"]:
        line_cell = "–"
    elif not lines["segments"]:
        line_cell = "no segments; recall 0 of %d skeleton px" % lines["skeleton_px"]
    else:
        line_cell = "precision %.1f %%, recall %.1f %% (%d segments)" % (100 * lines["precision"], 100 * lines["recall"], lines["segments"])
    ball = box(r["ball"]) + "; among candidates %d of %d" % (r["ball_candidates"]["found"], r["ball_candidates"]["labelled"])
    print("| %s | %d frames, no pose | %s | %s | %s | – | %s | %s |"
          % (name, r["frames"], boundary, ball, line_cell, box(r["goal_posts"]), box(r["robots"])))
PY
