"""The arm: the SymPy derivation, the code generated from it, kinematics and body geometry."""
