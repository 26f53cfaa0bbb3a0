"""Lighting (2.14.1): the equation in Numba (_equation), the state it reads packed once per draw
(pack), and the same equation in NumPy (reference), which the tests hold the Numba one to."""
