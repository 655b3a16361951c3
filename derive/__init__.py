"""derive: the SymPy derivation of the AUV dynamics and both AGDI loops (build time only)."""
