"""A generative model of the artist's brush motions (issue 16, item 1).

`representation` turns `BrushMotion`s into fixed-length feature vectors and back;
`augmentation`, `network` and `training` make the VAE over them, `trained` holds a trained
one and `generate` samples, reconstructs and interpolates with it; `baselines` (PCA, the
mean motion) and `metrics` score reconstructions, `two_sample` and `statistics` judge
generated motions against real ones, `comparison` puts all of that side by side on the
model's own split; `model_file` keeps a trained model on disk, `pictures` draws motions,
`synthetic` makes look-alike motions for tests.
"""
