"""RAPID out and in: the post, the writer and its files, the reader and interpreter."""
