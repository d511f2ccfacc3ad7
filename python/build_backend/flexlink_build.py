"""The build backend of flexlink_piezo: setuptools' own, refusing to build without the FMUs.

The package data — the packed FMUs and SSP systems under flexlink_piezo/fmus/ and the version in
flexlink_piezo/VERSION — are not in the repository: scripts/wheel.sh stages them beside a copy
of python/ and builds that. Building python/ itself would give a wheel without FMUs and with
setuptools' placeholder version 0.0.0, so this refuses it, saying what to run; and no sdist is
offered at all (its package data would need the Rust workspace to build).
"""

from pathlib import Path

from setuptools import build_meta as _setuptools
from setuptools.build_meta import (  # noqa: F401 - the hooks used as they are
    get_requires_for_build_editable,
    get_requires_for_build_wheel,
)

#: What scripts/wheel.sh stages, relative to the project folder (the hooks' working directory).
STAGED = ("flexlink_piezo/VERSION", "flexlink_piezo/fmus/FlexibleLinkPiezo.fmu")


def _require_staged() -> None:
    missing = [name for name in STAGED if not Path(name).is_file()]
    if missing:
        raise RuntimeError(
            f"flexlink_piezo: no {', '.join(missing)} in {Path.cwd()}: the wheel is built by "
            f"`cargo fmu build && bash scripts/wheel.sh` in the repository, which bundles the "
            f"FMUs (to run from a checkout, put python/ on PYTHONPATH instead)"
        )


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    """setuptools' hook, once the staged files are there."""
    _require_staged()
    return _setuptools.prepare_metadata_for_build_wheel(metadata_directory, config_settings)


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    """setuptools' hook, once the staged files are there."""
    _require_staged()
    return _setuptools.build_wheel(wheel_directory, config_settings, metadata_directory)


def prepare_metadata_for_build_editable(metadata_directory, config_settings=None):
    """setuptools' hook, once the staged files are there."""
    _require_staged()
    return _setuptools.prepare_metadata_for_build_editable(metadata_directory, config_settings)


def build_editable(wheel_directory, config_settings=None, metadata_directory=None):
    """setuptools' hook, once the staged files are there."""
    _require_staged()
    return _setuptools.build_editable(wheel_directory, config_settings, metadata_directory)


def build_sdist(sdist_directory, config_settings=None):
    """Refused: no sdist is offered."""
    raise RuntimeError(
        "flexlink_piezo offers no sdist: its package data are the packed FMUs, built from the "
        "Rust workspace by `cargo fmu build`; build the wheel with scripts/wheel.sh"
    )
