"""A written RAPID program read back and replayed through the cell model."""
