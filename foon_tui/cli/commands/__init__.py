"""One module per ``foon`` subcommand; each exposes ``register(subparsers)``."""
