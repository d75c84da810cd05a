"""Expressions: values and their evaluation against a model, simplification, values at an
instant."""
