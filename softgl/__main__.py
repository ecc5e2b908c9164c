"""``python -m softgl``: the ``softgl`` command (:mod:`softgl.cli`)."""
import sys

from .cli import main

sys.exit(main())
