//! rotorproof-failures (in progress).
