"""One module per command (or family of commands): each adds its own parsers and holds its handlers."""
