"""agdi: Adaptive Generalized Dynamic Inversion for AUV tracking, derived and compiled."""

__version__ = "0.1.0"
