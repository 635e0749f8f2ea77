"""The simulated on-track test (EN 14363): a run over a route and irregular track, and its criteria."""
