"""The track: routes (curves, transitions, cant), irregularities (measured and synthesised), the track inputs of
a run along them and the compiled track right-hand side."""
