"""Every function says what it takes (with units), returns and raises, with an example; the
stubs type every function the module has."""

import inspect
import pathlib

import pytest

import ahc

FUNCTIONS = ["simulate", "static", "size", "optimize", "optimize_families", "operability", "lift", "plan", "tune", "export_fmu", "study", "default_config"]
STUBS = pathlib.Path(ahc.__file__).with_name("__init__.pyi")


@pytest.mark.parametrize("name", FUNCTIONS)
def test_every_function_has_a_full_docstring(name):
    doc = inspect.getdoc(getattr(ahc, name))
    assert doc and len(doc.splitlines()) > 5, doc
    for section in ("Returns", "Examples"):
        assert f"\n{section}\n---" in doc, (name, section)
    if name != "default_config":
        assert "\nParameters\n---" in doc and "\nRaises\n---" in doc, name


def test_simulate_names_every_scenario_and_the_units():
    doc = inspect.getdoc(ahc.simulate)
    for scenario in ("static-hold", "drive-step", "heave", "landing", "sea", "splash", "station"):
        assert f'"{scenario}"' in doc
    assert "[s]" in doc and "progress" in doc and "KeyboardInterrupt" in doc


def test_the_stubs_type_every_function_and_config_key():
    stubs = STUBS.read_text()
    for name in FUNCTIONS:
        assert f"\ndef {name}(" in stubs, name
    assert "dict[str, Any]:\n" not in stubs.split("# --- Functions")[1]
    for section, keys in ahc.default_config().items():
        for key in keys:
            assert f'    "{section}.{key}",\n' in stubs, f"{section}.{key}"
