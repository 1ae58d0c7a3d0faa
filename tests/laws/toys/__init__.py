"""A toy law and a toy effect that follow the recipes of docs/engine.md and docs/laws.md; the
registration tests load them in a separate process, so they never reach the package's
registries or its compiled cache."""
