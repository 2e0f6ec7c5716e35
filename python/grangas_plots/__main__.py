"""Entry point: ``python3 -m grangas_plots figures ...`` (see cli.py)."""
import sys

from grangas_plots.cli import main

sys.exit(main())
