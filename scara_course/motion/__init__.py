"""From path to motion: time parameterisation, tracking control, simulation."""
