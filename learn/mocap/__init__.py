"""Motion capture processing: OptiTrack Motive takes in, the artist's strokes out.

The paper's first workflow: an artist paints with a brush fixture tracked as one rigid body,
on a sheet tracked as another; the stream is cut into single strokes with a height cut-off
and each stroke is kept as a `planner.brush_motions.motion.BrushMotion` centred on its grid cell.

    motive      the Motive CSV export, read by its labels (formats 1.21 to 1.25)
    track       one rigid body's poses: short gaps filled, long gaps reported, smoothed
    tip         the brush tip and the sheet frame: the tip path and brush frame in S
    pivot       the tip offset from a pivot take (least squares)
    split       contact detection and cutting into strokes on the sheet's grid
    read        one entry point for every motion source (JSON, paper layout, take)

and, because no raw take is public, generated takes for tests and benchmarks:

    synthetic_strokes  contact phases: built-in strokes and the paper's recorded motions
    synthetic_take     a painting session (and a pivot take) with its ground truth
    motive_writer      Motive CSV exports in each format version's layout

Lives in `learn` (it produces motions from human demonstration, as learn's generators
produce strokes); it imports `planner` and `cell`, never the reverse.
"""
