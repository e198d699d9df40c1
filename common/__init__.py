"""What every layer shares: atomic file output."""
