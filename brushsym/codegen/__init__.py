"""Generation of numeric evaluators (NumPy and C99) from verified claims."""
