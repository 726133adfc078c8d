"""Loading a vehicle file of either model: the half-car (MODEL.md) or the full vehicle (FULLCAR.md).

The model is chosen explicitly at the top of the file (``model = "full"``; ``"half"`` or no
``model`` key: the half-car), never by which keys happen to exist (FULLCAR.md 1).
"""
from __future__ import annotations

from pathlib import Path

from .fullcar import _default_full_vehicle, full_vehicle_from_dict
from .halfcar import _default_vehicle, read_toml, vehicle_from_dict
from .units import VehicleError

MODELS = ("half", "full")


def file_model(data):
    """The model a parsed vehicle file describes: ``"half"`` (the default) or ``"full"``."""
    model = data.get("model", "half") if isinstance(data, dict) else "half"
    if model not in MODELS:
        raise VehicleError(f"model: unknown model {model!r} (one of: {', '.join(MODELS)})")
    return model


def any_vehicle_from_dict(data, source="dict", base_dir=None):
    """A :class:`Vehicle` or :class:`FullVehicle` from a parsed file, by its ``model`` key
    (``base_dir``: the folder of a full vehicle's relative tire files)."""
    if file_model(data) == "full":
        return full_vehicle_from_dict(data, source, base_dir)
    return vehicle_from_dict(data, source)


def load_vehicle(path=None, *, model=None):
    """Load and validate a vehicle TOML file; without ``path``, a built-in default vehicle.

    Parameters
    ----------
    path : str or Path, optional
        A vehicle file (see ``rollplane init`` for a commented template). Its top-level
        ``model = "full"`` makes it a full vehicle; ``"half"`` or no ``model``, a half-car.
    model : {"half", "full"}, optional
        Without ``path``: which default vehicle (default ``"half"``). With ``path``: the model the
        file must describe (else an error naming ``model``); default: whichever it says.

    Returns
    -------
    Vehicle or FullVehicle

    Raises
    ------
    VehicleError
        For unreadable files and every invalid field, with the field's name in the message.
    """
    if model is not None and model not in MODELS:
        raise VehicleError(f"model: unknown model {model!r} (one of: {', '.join(MODELS)})")
    if path is None:
        return _default_full_vehicle() if model == "full" else _default_vehicle()
    source = str(path)
    data = read_toml(path, "vehicle file", VehicleError)
    try:
        vehicle = any_vehicle_from_dict(data, source, Path(path).parent)
        if model is not None and vehicle.model != model:
            raise VehicleError(f"model: the file describes a {vehicle.model} vehicle, "
                               f"expected {model}")
    except VehicleError as exc:
        raise VehicleError(f"vehicle file {source}: {exc}") from None
    return vehicle


def load_full_vehicle(path=None):
    """Load a full-vehicle file (``model = "full"``); without ``path``, the default full vehicle
    (FULLCAR.md 4). Same as ``load_vehicle(path, model="full")``."""
    return load_vehicle(path, model="full")
