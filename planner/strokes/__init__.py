"""Strokes in: the Stroke type, stroke files and readers, quantisation, rasters."""
