"""Wheel/rail geometry, a leaf both sides use: profile files, the rigid contact search, equivalent conicity, Hertz
and Kalker.  numpy/scipy only; imports nothing else of railhunt (modelgen builds its contact tables on it)."""
