"""Tabulated connections (locomotion) are cached in a temporary folder, not the user's cache."""

import pytest


@pytest.fixture(autouse=True)
def _connection_cache(tmp_path_factory, monkeypatch):
    monkeypatch.setenv("GEOMOTION_CACHE", str(tmp_path_factory.getbasetemp() / "connections"))
