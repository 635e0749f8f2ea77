"""railhunt's command line: ``cli`` (the parser and error handling), ``validate`` (input checks and their
one-line errors), ``output`` (progress bars, atomic files), ``commands/`` and ``figures/``."""
