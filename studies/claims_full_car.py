"""The full-car claims of the thesis (chapter 4, Appendices 2 and 3), decided by the engine.

The code is :mod:`studies.claims_chapter_4` (chapter 4) and
:mod:`studies.claims_appendices` (Appendices 2 and 3), the thesis's words
:mod:`studies.quotes` (``chapter_4``, ``appendix_2``, ``appendix_3``); this module
re-exports their names, so ``studies.claims_full_car.X`` keeps working.
"""
from __future__ import annotations

from .claims import Claim
from .claims_appendices import appendices  # noqa: F401  (re-exported)
from .claims_chapter_4 import (  # noqa: F401  (re-exported)
    CONFIGS, OMEGA_FULL, WINDOW, SETTLE, AFTER, KINDS, periodic, quarter, h2, chuck, peaks, settling_time, energy,
    oscillation_rate, first_local_maximum, chapter_4_model, chapter_4_periodic, chapter_4_chuck_hole,
    chapter_4_random_road,
)


def claims() -> list[Claim]:
    """The chapter 4 claims in thesis order."""
    return chapter_4_model() + chapter_4_periodic() + chapter_4_chuck_hole() + chapter_4_random_road()
