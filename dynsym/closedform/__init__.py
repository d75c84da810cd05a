"""Closed-form dynamics: the motion by direct integration of the equations of motion,
work and energy, impulse and momentum (the seed's Chapters 2-4)."""
