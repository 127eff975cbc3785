//! rotorproof-matrix (in progress).
