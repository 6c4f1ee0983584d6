"""The ``repro`` command line (``repro.cli.main``); ``main`` is the console script."""

from repro.cli.main import app, main

__all__ = ["app", "main"]
