"""Fixtures of the sea_joint Python tests (helpers are in sea_helpers.py)."""

import pytest

import sea_joint as sj


@pytest.fixture
def preset() -> sj.ActuatorParams:
    """The thesis actuator, williamson1995."""
    return sj.ActuatorParams.preset("williamson1995")
