"""Recordings to Rerun and the thesis's walking figures redrawn from runs."""
