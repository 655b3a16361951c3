"""`python -m agdi`."""

import sys

from agdi.cli import main

sys.exit(main())
