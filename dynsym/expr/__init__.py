"""Expressions: syntax nodes, the function registry, evaluation against a model."""
