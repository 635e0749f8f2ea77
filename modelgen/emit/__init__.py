"""From the symbolic model to files: CasADi functions with exact Jacobians, C code through the templates, the
manifest, and the check that a generated folder matches its source."""
