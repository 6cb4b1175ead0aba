"""``stickinsect bench``: speed measured and printed as tables, never asserted."""
