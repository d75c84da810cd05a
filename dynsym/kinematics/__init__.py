"""Kinematics: the seed's Chapter 1 analyses built on the model's engine
(:class:`dynsym.model.Kinematics`): path coordinates, moving frames, contact, instant
centres, independence of constraints."""
