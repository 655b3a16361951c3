"""User-facing errors: one line, naming the field, the value and what is allowed (exit 2)."""


class UserError(Exception):
    """A mistake in the user's input (file, option, value); the CLI prints it and exits 2."""


class SimulationStoppedError(Exception):
    """A run stopped early (NaN or divergence); carries the message with time, state and cause."""
