"""Printing results: plain text, LaTeX, JSON."""
