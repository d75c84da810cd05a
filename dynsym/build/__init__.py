"""Building the model: a DSL file's syntax tree to the frozen :class:`~dynsym.model.Model`
(names resolved, every statement checked against the kinematics, kinetics, equation-of-
motion methods and query functions it names), and reading a DSL file or text
(:func:`~dynsym.build.source.parse`, :func:`~dynsym.build.source.load`)."""
