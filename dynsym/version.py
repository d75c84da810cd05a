"""The version of dynsym (``dynsym.__version__``)."""

__version__ = "0.1.0"
