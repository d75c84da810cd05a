"""The DSL: grammar, syntax trees (statements, expression nodes), parser (text to syntax
tree) and builder (syntax tree to model)."""
