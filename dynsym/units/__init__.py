"""Physical units and dimensions: pint's registry for unit text and conversion,
dimensions of expressions (:mod:`.dimension`)."""
