"""`python -m flexlink_piezo`: the command line (`flexlink_piezo.cli`)."""

import sys

from .cli import main

sys.exit(main())
