"""The public namespace: every front door at the top level, unique names, a light import."""

import importlib
import inspect
import pkgutil
import subprocess
import sys

import pytest

import geomotion as gm


def _modules():
    for info in pkgutil.walk_packages(gm.__path__, "geomotion."):
        if info.name.endswith("__main__"):
            continue
        yield importlib.import_module(info.name)


def test_every_top_level_name_resolves_and_is_listed_in_dir():
    for name in gm.__all__:
        assert getattr(gm, name) is not None, name
    assert set(gm.__all__) <= set(dir(gm))
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        _ = gm.nope


def test_every_module_declares_all_and_its_names_exist():
    for module in _modules():
        names = getattr(module, "__all__", None)
        assert names is not None, f"{module.__name__} has no __all__"
        for name in names:
            assert hasattr(module, name), f"{module.__name__}.__all__ names missing {name}"


REGISTRIES = {"STUDIES"}  # each chapter's studies package registers its studies under this name


def test_public_names_are_unique_across_the_packages():
    owners: dict[str, tuple[str, object]] = {}
    clashes = []
    for module in _modules():
        if module.__name__.startswith("geomotion.cli"):
            continue  # command functions are named after their commands
        for name in getattr(module, "__all__", []):
            value = getattr(module, name)
            if isinstance(value, type(gm)) or name in REGISTRIES:
                continue
            if name in owners and owners[name][1] is not value:
                clashes.append(f"{name}: {owners[name][0]} and {module.__name__}")
            owners.setdefault(name, (module.__name__, value))
    assert not clashes, clashes


def test_import_is_light():
    code = (
        "import sys, geomotion; heavy = [m for m in ('sympy', 'casadi', 'matplotlib', "
        "'scipy', 'dask') if m in sys.modules]; print(','.join(heavy))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""


def test_help_lists_every_chapter():
    doc = gm.__doc__
    for chapter in ("ch. 2", "ch. 3", "ch. 4", "ch. 5", "ch. 6", "ch. 7"):
        assert chapter in doc


@pytest.mark.parametrize(
    ("module", "old", "new"),
    [
        ("geomotion", "COSTS", "PLAN_COSTS"),
        ("geomotion.planning", "COSTS", "PLAN_COSTS"),
        ("geomotion.impact", "kinetic_energy", "puck_kinetic_energy"),
        ("geomotion.locomotion", "trajectory_costs", "gait_trajectory_costs"),
    ],
)
def test_former_names_still_work_with_a_deprecation_warning(module, old, new):
    package = importlib.import_module(module)
    with pytest.warns(DeprecationWarning, match=new):
        value = getattr(package, old)
    assert value is getattr(package, new) or value == getattr(package, new)
    assert old not in package.__all__


def test_lazy_exports_are_their_modules_objects_even_after_every_submodule_is_imported():
    # a lazy name equal to a submodule's name would be shadowed by the module once imported
    for package in (
        "planning",
        "locomotion",
        "impact",
        "jumping",
        "mechanics",
        "geometry",
        "empirical",
    ):
        module = importlib.import_module(f"geomotion.{package}")
        for info in pkgutil.iter_modules(module.__path__):
            importlib.import_module(f"geomotion.{package}.{info.name}")
        for name in module.__all__:
            home = getattr(module, "_EXPORTS", {}).get(name)
            value = getattr(module, name)
            assert not inspect.ismodule(value), f"geomotion.{package}.{name} is a module"
            if home is not None:
                assert value is getattr(importlib.import_module(home), name)
