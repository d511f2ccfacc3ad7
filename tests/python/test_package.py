"""The Python package python/flexlink_piezo as its users meet it: every public function and
method annotated, the move and controller protocols, and its dependencies declared (every
import, as compatible ranges, each pin of requirements.txt inside its range).

Pure inspection: no FMU is run. metrics.py and moves.py are left out of the annotation check
(they are being rewritten on their own)."""

import ast
import importlib
import inspect
import sys
import tomllib
import typing
from importlib.metadata import packages_distributions
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

import flexlink_piezo
from flexlink_piezo import protocols

REPO = Path(__file__).resolve().parents[2]
PACKAGE = REPO / "python" / "flexlink_piezo"
PYPROJECT = REPO / "python" / "pyproject.toml"
REQUIREMENTS = Path(__file__).with_name("requirements.txt")
LEFT_OUT = {"flexlink_piezo.metrics", "flexlink_piezo.moves"}


def _public_callables():
    """(qualified name, function) of every public function of `__all__` and every public
    method of its classes, defined in the package outside LEFT_OUT."""
    out = []
    for name in flexlink_piezo.__all__:
        obj = getattr(flexlink_piezo, name)
        module = getattr(obj, "__module__", "")
        if module in LEFT_OUT or not module.startswith("flexlink_piezo"):
            continue
        if inspect.isfunction(obj):
            out.append((name, obj))
        elif inspect.isclass(obj):
            for attr, member in vars(obj).items():
                own = getattr(member, "__module__", "").startswith("flexlink_piezo")
                if own and inspect.isfunction(member) and (
                    not attr.startswith("_") or attr == "__init__"
                ):
                    # A dataclass's generated __init__ is annotated by its fields.
                    out.append((f"{name}.{attr}", member))
    return out


def _hints(func):
    """get_type_hints of `func`, with `distributed` resolvable (the sweep imports it only when
    it starts, for speed, and names it in annotations)."""
    globalns = dict(vars(importlib.import_module(func.__module__)))
    if "distributed" not in globalns:
        import distributed

        globalns["distributed"] = distributed
    return typing.get_type_hints(func, globalns=globalns)


PUBLIC = _public_callables()


def test_the_public_api_is_found():
    names = {n for n, _ in PUBLIC}
    # The entry points the package's docstring names; a rename must show up here.
    assert {"run", "run_system", "sweep", "sweep_serial", "PlantInstance.simulate"} <= names
    assert not any(n.startswith(("metrics", "make_move")) for n in names)


@pytest.mark.parametrize("name,func", PUBLIC, ids=[n for n, _ in PUBLIC])
def test_every_public_function_is_annotated(name, func):
    hints = _hints(func)
    params = [
        p for p in inspect.signature(func).parameters.values()
        if p.name not in ("self", "cls")
    ]
    missing = [p.name for p in params if p.name not in hints]
    assert not missing, f"{name}: parameters without an annotation: {missing}"
    assert "return" in hints, f"{name}: no return annotation"


def test_the_run_functions_take_the_protocols():
    for func in (flexlink_piezo.run, flexlink_piezo.PlantInstance.simulate):
        hints = _hints(func)
        assert protocols.Move in typing.get_args(hints["move"]), func.__qualname__
        assert protocols.Controller in typing.get_args(hints["controller"]), func.__qualname__


def test_the_package_s_moves_and_controllers_satisfy_the_protocols():
    scenario = flexlink_piezo.Scenario()
    assert isinstance(scenario.move(), flexlink_piezo.Move)
    assert isinstance(flexlink_piezo.PController(kp=600.0), flexlink_piezo.Controller)
    # The SSP system's units stand in for them in run_system (checked on the class: making
    # one needs an FMU).
    for cls, proto in ((flexlink_piezo.MotionUnit, protocols.Move),
                       (flexlink_piezo.ControllerUnit, protocols.Controller)):
        for method in proto.__dict__:
            if not method.startswith("_") and callable(getattr(proto, method)):
                assert callable(getattr(cls, method, None)), f"{cls.__name__}.{method}"
    # And a plain object is neither.
    assert not isinstance(object(), flexlink_piezo.Move)
    assert not isinstance(scenario.move(), flexlink_piezo.Controller)


def _imported_top_level_modules():
    """{module: first file importing it} of every absolute import in the package's sources."""
    found = {}
    for path in sorted(PACKAGE.glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names = [node.module]
            else:
                continue
            for n in names:
                found.setdefault(n.split(".")[0], path.name)
    return found


def _declared():
    project = tomllib.loads(PYPROJECT.read_text())["project"]
    return {canonicalize_name(r.name): r for r in map(Requirement, project["dependencies"])}


def _pins():
    pins = {}
    for line in REQUIREMENTS.read_text().splitlines():
        line = line.split("#")[0].strip()
        if line:
            r = Requirement(line)
            pins[canonicalize_name(r.name)] = r
    return pins


def test_every_import_is_a_declared_dependency():
    declared = _declared()
    distributions = packages_distributions()
    undeclared = []
    for module, where in _imported_top_level_modules().items():
        if module in sys.stdlib_module_names or module == "flexlink_piezo":
            continue
        names = {canonicalize_name(d) for d in distributions.get(module, [module])}
        if not names & declared.keys():
            undeclared.append(f"{module} (imported by {where}, distribution {sorted(names)})")
    assert not undeclared, f"imported but not in {PYPROJECT.name}: {undeclared}"


def test_dependencies_are_ranges_and_the_pins_lie_inside_them():
    declared = _declared()
    assert str(declared["fmpy"].specifier) in ("<0.4,>=0.3.32", ">=0.3.32,<0.4")
    pins = _pins()
    for name, req in declared.items():
        ops = {s.operator for s in req.specifier}
        assert ">=" in ops and "<" in ops and not ops & {"==", "==="}, (
            f"{name}: {req.specifier} is not a compatible range (>= lower, < upper)"
        )
        assert name in pins, f"{name} is not pinned in {REQUIREMENTS.name}"
        pinned = [s for s in pins[name].specifier if s.operator == "=="]
        assert len(pinned) == 1, f"{REQUIREMENTS.name}: {name} is not pinned with =="
        assert req.specifier.contains(pinned[0].version), (
            f"{name}=={pinned[0].version} of {REQUIREMENTS.name} is outside {req.specifier}"
        )
