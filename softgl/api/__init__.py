"""gl* entry points: validate, then record a GL error or store state. Never touch pixels."""
