#!/usr/bin/python3
"""Compares the projection-uncertainty map of `calibrate-intrinsics --json` with mrcal's.

usage: scripts/compare_uncertainty_mrcal.py CALIBRATION.json

CALIBRATION.json is what `soccer-vision-cli calibrate-intrinsics ... --json` printed for a
chessboard (or circle grid) calibration with the plumb_bob or rational model. The same points are
solved again by mrcal (Debian: apt-get install python3-mrcal), started from our solution, with
mrcal's regularisation, outlier rejection and board-warp solve off so that both solve the same
problem; then mrcal's projection_uncertainty (worst direction, at infinity, the observation noise
taken from the residuals, as ours) is evaluated at the nodes of our map. Prints one line per
figure and a JSON object on the last line. Exit 2 on bad input, 3 when mrcal is missing.
"""
import json
import math
import sys


def fail(message, code=2):
    print(f"compare_uncertainty_mrcal: {message}", file=sys.stderr)
    sys.exit(code)


def main():
    if len(sys.argv) != 2:
        fail("usage: compare_uncertainty_mrcal.py CALIBRATION.json")
    try:
        import numpy as np
        import mrcal
    except ImportError as e:
        fail(f"mrcal is not installed ({e}); apt-get install python3-mrcal", 3)
    try:
        with open(sys.argv[1]) as f:
            d = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{sys.argv[1]}: {e}")
    models = {"plumb_bob": ("LENSMODEL_OPENCV5", 5), "rational": ("LENSMODEL_OPENCV8", 8)}
    if d.get("model") not in models:
        fail(f"{sys.argv[1]}: model {d.get('model')!r}: only plumb_bob and rational have an mrcal counterpart here")
    lensmodel, ncoeffs = models[d["model"]]
    objects = np.array(d["object_points"], dtype=float)
    if len(objects) < 4 or np.any(objects[:, 2] != 0):
        fail(f"{sys.argv[1]}: object_points: expected a flat board")
    # mrcal's board is a regular grid: recover its spacing and shape from the object points.
    xs, ys = np.unique(np.round(objects[:, 0], 9)), np.unique(np.round(objects[:, 1], 9))
    spacing = float(xs[1] - xs[0])
    width, height = len(xs), len(ys)
    if width * height != len(objects) or abs((ys[1] - ys[0]) - spacing) > 1e-9:
        fail(f"{sys.argv[1]}: object_points: not a regular square grid (mrcal needs one)")
    cell = {i: (int(round((o[1] - ys[0]) / spacing)), int(round((o[0] - xs[0]) / spacing))) for i, o in enumerate(objects)}
    if xs[0] != 0 or ys[0] != 0:
        fail(f"{sys.argv[1]}: object_points: the grid must start at the board's origin")

    views = d["views_used"]
    observations = np.full((len(views), height, width, 3), -1.0)
    frames = np.zeros((len(views), 6))
    for k, v in enumerate(views):
        for pid, u, w in v["points"]:
            r, c = cell[int(pid)]
            observations[k, r, c] = (u, w, 1.0)
        frames[k, :3], frames[k, 3:] = v["rvec"], v["tvec"]
    intrinsics = np.array([[d["fx"], d["fy"], d["cx"], d["cy"]] + list(d["dist"][:ncoeffs])], dtype=float)
    if intrinsics.shape[1] != 4 + ncoeffs:
        fail(f"{sys.argv[1]}: dist: expected {ncoeffs} coefficients for {d['model']}")
    size = d["image_size"]
    inputs = dict(intrinsics=intrinsics,
                  extrinsics_rt_fromref=np.zeros((0, 6)),
                  frames_rt_toref=frames,
                  points=None,
                  observations_board=observations,
                  indices_frame_camintrinsics_camextrinsics=np.array([[k, 0, -1] for k in range(len(views))], dtype=np.int32),
                  observations_point=None,
                  indices_point_camintrinsics_camextrinsics=None,
                  lensmodel=lensmodel,
                  imagersizes=np.array([size], dtype=np.int32),
                  calibration_object_spacing=spacing,
                  calobject_warp=None,
                  do_optimize_intrinsics_core=True,
                  do_optimize_intrinsics_distortions=True,
                  do_optimize_extrinsics=True,  # no camera but the reference: nothing to move
                  do_optimize_frames=True,
                  do_optimize_calobject_warp=False,
                  do_apply_regularization=False,
                  do_apply_outlier_rejection=False)
    stats = mrcal.optimize(**inputs)
    model = mrcal.cameramodel(optimization_inputs=inputs, icam_intrinsics=0)
    rms = float(stats["rms_reproj_error__pixels"])

    u = d["uncertainty"]
    step, cols, rows = u["step_px"], u["columns"], u["rows"]
    nodes = [(min(c * step, size[0] - 1), min(r * step, size[1] - 1)) for r in range(rows) for c in range(cols)]
    ours = np.array([math.nan if s is None else s for s in u["sigma_px"]], dtype=float)
    q = np.array(nodes, dtype=float)
    v = mrcal.unproject(q, *model.intrinsics())
    theirs = mrcal.projection_uncertainty(v, model=model, atinfinity=True, what="worstdirection-stdev")
    ok = np.isfinite(ours) & np.isfinite(theirs) & (theirs > 0)
    ratio = ours[ok] / theirs[ok]
    fx_mrcal = float(model.intrinsics()[1][0])
    result = {
        "views": len(views), "model": d["model"], "mrcal_lensmodel": lensmodel,
        "rms_ours_px": d["rms"], "rms_mrcal_px": rms, "fx_ours": d["fx"], "fx_mrcal": fx_mrcal,
        "nodes": int(ok.sum()),
        "mean_ours_px": float(np.mean(ours[ok])), "mean_mrcal_px": float(np.mean(theirs[ok])),
        "max_ours_px": float(np.max(ours[ok])), "max_mrcal_px": float(np.max(theirs[ok])),
        "ratio_median": float(np.median(ratio)), "ratio_p5": float(np.percentile(ratio, 5)),
        "ratio_p95": float(np.percentile(ratio, 95)),
        "worst_relative_difference": float(np.max(np.abs(ratio - 1))),
    }
    print(f"{len(views)} views, {d['model']} / {lensmodel}: RMS ours {d['rms']:.4f} px, mrcal {rms:.4f} px; "
          f"fx ours {d['fx']:.3f}, mrcal {fx_mrcal:.3f}")
    print(f"uncertainty over {result['nodes']} nodes: mean ours {result['mean_ours_px']:.4f} px, mrcal "
          f"{result['mean_mrcal_px']:.4f} px; largest ours {result['max_ours_px']:.3f} px, mrcal {result['max_mrcal_px']:.3f} px")
    print(f"ours / mrcal per node: median {result['ratio_median']:.4f}, 5-95 % {result['ratio_p5']:.4f}-"
          f"{result['ratio_p95']:.4f}, worst relative difference {result['worst_relative_difference']:.4f}")
    print(json.dumps(result))


if __name__ == "__main__":
    main()
