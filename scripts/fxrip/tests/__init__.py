"""Unit checks of the FXRIP package against known answers; run by tests/integration/fxrip.sh."""
