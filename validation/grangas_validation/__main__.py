"""Entry point: ``python3 -m grangas_validation {collect,table,transient,modes,runs} ...``."""
import sys

from grangas_validation.cli import main

sys.exit(main())
