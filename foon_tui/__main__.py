from .cli.dispatch import run

run()
