"""Comparing a reproduction record with its independent recomputation, shared by the
quarter-car and full-car reproduction tests."""
from __future__ import annotations

import pytest

from studies.claims import holds


def assert_record_agrees(ident: str, record: dict, value: float, rel: float, ab: float) -> None:
    """The record's engine value equals the independent ``value`` within ``rel``/``ab``,
    and a criterion record reaches the same verdict from either."""
    assert record["engine"] == pytest.approx(value, rel=rel, abs=ab), ident
    if record["kind"] == "criterion":
        op, bound = record["criterion"].split()[1:3]
        assert holds((op, float(bound)), value) == holds((op, float(bound)), record["engine"]), ident
