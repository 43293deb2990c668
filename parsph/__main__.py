"""``python -m parsph CASE.yaml`` (see `parsph.cli`)."""
import sys

from .cli import main

sys.exit(main())
