"""The package imports and its compiled core is present."""

import squirmers


def test_version_and_core():
    assert squirmers.__version__ == "0.1.0"
    assert issubclass(squirmers.SimulationError, RuntimeError)
