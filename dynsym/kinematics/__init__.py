"""Kinematics: the seed's Chapter 1 methods, computed from a model."""

from .engine import Kinematics

__all__ = ["Kinematics"]
