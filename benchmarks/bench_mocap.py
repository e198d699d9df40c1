"""Reading and splitting a 20-minute motion capture take of about 150 strokes.

Generates a Motive 1.23 export (`learn.mocap.synthetic_take`: built-in strokes cycling over
a 4 x 5 sheet, 3.5 to 6.5 s pauses above each stroke and a trip to the paint cups every 5
strokes, noise of 0.1 mm and 0.1 deg, short and long occlusions, rigid-body marker columns
as real exports carry), then times, warm (imports done beforehand):

* reading the CSV (the two rigid bodies, by name),
* the pose tracks (gap filling, Savitzky-Golay smoothing) and the tip in the sheet frame,
* segmentation into strokes,

and checks the split against the take's ground truth (strokes found, contact frames, tip
RMS). Replay timing is for the replay job to add.

    python benchmarks/bench_mocap.py [--minutes 20] [--strokes 150] [--seed 1] [--no-markers]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=20.0)
    parser.add_argument("--strokes", type=int, default=150)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--no-markers", action="store_true", help="rigid bodies only")
    args = parser.parse_args(argv)

    import numpy as np
    import scipy.signal  # noqa: F401  (the stages import these lazily: kept out of the timing)
    import scipy.spatial.transform  # noqa: F401

    from learn.mocap.motive import read_motive_csv
    from learn.mocap.split import SplitOptions, split_tip_path
    from learn.mocap.synthetic_take import session_take
    from learn.mocap.tip import tip_path
    from learn.mocap.track import pose_track

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "take.csv"
        t0 = time.perf_counter()
        truth, session = session_take(path, args.minutes, args.strokes, args.seed,
                                      not args.no_markers)
        made = time.perf_counter() - t0
        options = SplitOptions(tip_offset=session.tip_offset)
        t0 = time.perf_counter()
        take = read_motive_csv(path, [options.brush, options.paper])
        t1 = time.perf_counter()
        tracks = {n: pose_track(n, take.t, b.p, b.q, take.frame_time)
                  for n, b in take.bodies.items()}
        tip = tip_path(take.t, tracks[options.paper], tracks[options.brush],
                       np.asarray(options.tip_offset))
        t2 = time.perf_counter()
        result = split_tip_path(take, tip, options)
        t3 = time.perf_counter()
        size = path.stat().st_size / 2 ** 20
    n = len(take.frames)
    print(f"take: {n} frames ({n / 120 / 60:.1f} min at 120 fps), {args.strokes} strokes, "
          f"{size:.0f} MiB CSV ({'rigid bodies only' if args.no_markers else 'with markers'}); "
          f"generated in {made:.1f} s")
    print(f"{'read CSV':>22} {t1 - t0:7.2f} s")
    print(f"{'tracks + tip in sheet':>22} {t2 - t1:7.2f} s")
    print(f"{'segmentation':>22} {t3 - t2:7.2f} s")
    print(f"{'total':>22} {t3 - t0:7.2f} s  ({n / (t3 - t0) / 1000:.0f} k frames/s)")
    found = len(result.strokes)
    ok = found == len(truth.strokes) and not result.issues
    if found == len(truth.strokes):
        errors = [(s.rows[s.motion.contact[0]] - e.contact[0], s.rows[s.motion.contact[1]]
                   - e.contact[1]) for s, e in zip(result.strokes, truth.strokes)]
        rms = [np.sqrt(np.mean(np.sum((s.motion.p + np.append(s.motion.centre, 0)
                                       - truth.p_ST[s.rows]) ** 2, axis=1)))
               for s in result.strokes]
        worst = int(np.abs(errors).max())
        ok &= worst <= 2 and max(rms) < 0.5e-3
        print(f"strokes {found}/{len(truth.strokes)}; contact frames within {worst}; tip RMS "
              f"median {np.median(rms) * 1000:.2f} mm, worst {max(rms) * 1000:.2f} mm; "
              f"{sum(bool(s.motion.flags) for s in result.strokes)} flagged")
    else:
        print(f"strokes {found}/{len(truth.strokes)}: {[i.why for i in result.issues]}")
    print(f"  {'PASS' if ok else 'FAIL'}: every stroke found, contact within 2 frames, tip "
          f"within 0.5 mm RMS")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
