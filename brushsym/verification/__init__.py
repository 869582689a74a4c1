"""Claims and their verification: the registry (:mod:`.claims`), the kinds of check a claim carries
(:mod:`.checks`), running them (:mod:`.verify`), the equation coverage (:mod:`.coverage`), the
per-claim disk cache (:mod:`.cache`), golden high-precision references (:mod:`.golden`) and what the
documentation shows of a claim (:mod:`.display`)."""
