"""The arm: symbolic derivations, generated numeric code, kinematics and dynamics."""
