"""A generative model of the artist's brush motions (issue 16, item 1).

`representation` turns `BrushMotion`s into fixed-length feature sequences and back,
`network` and `training` are the VAE over them, `baselines` the PCA and mean-motion
references it is scored against, `generate` samples, reconstructs and interpolates,
`two_sample` and `statistics` judge generated motions against real ones, `model_file` keeps
a trained model on disk, `pictures` draws motions, `synthetic` makes look-alike motions for
tests.
"""
