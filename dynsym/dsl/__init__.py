"""The DSL: grammar, syntax trees (statements, expression nodes) and the parser (text to
syntax tree); :mod:`dynsym.build` turns the tree into a model."""
