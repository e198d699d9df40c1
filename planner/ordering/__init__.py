"""Strokes -> plan: footprints and precedence, the painting order, the paint schedule."""
