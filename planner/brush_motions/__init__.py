"""Recorded brush motions in: the BrushMotion type, the paper's layout, bristle's motion file."""
