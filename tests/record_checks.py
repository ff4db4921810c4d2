"""Comparing a reproduction record with its independent recomputation, shared by the
quarter-car and full-car reproduction tests."""
from __future__ import annotations

import functools

import pytest

from studies.claims import holds


def assert_record_agrees(ident: str, record: dict, value: float, rel: float, ab: float) -> None:
    """The record's engine value equals the independent ``value`` within ``rel``/``ab``,
    and a criterion record reaches the same verdict from either."""
    assert record["engine"] == pytest.approx(value, rel=rel, abs=ab), ident
    if record["kind"] == "criterion":
        op, bound = record["criterion"].split()[1:3]
        assert holds((op, float(bound)), value) == holds((op, float(bound)), record["engine"]), ident


@functools.cache
def engine_records() -> dict:
    """The engine's reproduction records by id, computed on first use (not at
    collection, which every xdist worker does for every file: the table takes 11 s)."""
    from studies import reproduction

    return {r["id"]: r for r in reproduction.records()}
