"""Kinetics: inertia, loads, energy and momentum of particles and rigid bodies."""
