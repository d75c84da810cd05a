"""The DSL: grammar, parser (text to syntax tree) and builder (syntax tree to model)."""
