"""Figures of the documentation, one module per part of the paper; each figure draws a closed form
beside an independent computation and returns the text of its validation."""
