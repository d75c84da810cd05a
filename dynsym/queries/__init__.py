"""Answering a model's queries: instants, solves, derivation of results."""
