"""The runtime at the bottom: loading a generated model (compiled C or CasADi's VM), its manifest's structure,
where models live, batch evaluation, interrupts, option checks.  Imports nothing else of railhunt."""
