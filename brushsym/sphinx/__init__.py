"""The documentation: the Sphinx extension (:mod:`.ext`), regenerating the figures outside Sphinx
(:mod:`.figures`) and the figures themselves, one module per part of the paper (:mod:`.plots`)."""
