"""The model: frozen frames, points, symbols and queries."""

from .engine import Kinematics
from .model import (Constant, Coordinate, Equation, Find, Frame, GivenFunction, Instant,
                    Model, NamedVector, Point, Solve, Speed)
from .vector import Vector

__all__ = ["Constant", "Coordinate", "Equation", "Find", "Frame", "GivenFunction", "Instant",
           "Kinematics", "Model", "NamedVector", "Point", "Solve", "Speed", "Vector"]
