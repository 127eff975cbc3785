//! rotorproof-multipoly (in progress).
