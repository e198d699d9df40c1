"""Pictures: previews, the order plot, reach maps, cycle-time charts, the animation."""
