"""``python -m repro.cli``: the same as the ``repro`` console script."""

from repro.cli.main import main

main()
