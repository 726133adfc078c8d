"""The vehicle models rollplane can run, by the ``model`` a vehicle file names.

Each entry is a module that plugs into the solver (:mod:`rollplane.solve`): it defines ``NAME``,
``STATE_NAMES``, ``N_STATE``, ``OUTPUT_COLUMNS``, ``N_OUTPUTS``, ``PRESETS``, ``WHEELS``, its compiled
``evaluate`` and ``KERNEL`` (:func:`rollplane.integrator.build`), and the Python layer
``static_equilibrium``, ``parameter_vector``, ``set_inputs``, ``input_tables``,
``set_steady_inputs``, ``without_damping``, ``initial_state``, ``apply_damper``, ``damper_names``,
``derived_data``; optionally ``default_max_step(params)``, the largest step [s] of a run with
that parameter vector when the caller gives none (the handling model's on a flat road; without
it the project's :data:`rollplane.solve.DEFAULT_MAX_STEP`, :func:`rollplane.solve.max_step_of`).
A new model (a pitch-plane car, a quarter car) is a new module and a new line here; the solver
does not change.
"""
from __future__ import annotations

import importlib

MODEL_MODULES = {
    "half": "rollplane.models.halfcar",    # MODEL.md: the roll-plane half-car of the paper
    "full": "rollplane.models.fullcar",  # FULLCAR.md: the full vehicle (heave, pitch, roll)
    "handling": "rollplane.models.handling",   # HANDLING.md: the full vehicle steered
}
# inputs that steer the vehicle (HANDLING.md 3): they run the handling model of a full vehicle
STEERING_INPUTS = ("ramp-steer", "step-steer", "sine-steer", "sweep-steer", "sine-dwell",
                   "fishhook", "lane-change", "steer-table", "tilt-table")
# measured runs of a vehicle that another model runs, by the run's kind (the other module's
# RUN_KINDS): a full vehicle's steering run is a run of its handling model (HANDLING.md 3)
RUN_MODELS = {"full": ("handling",)}


def module(name):
    """The model module of a model name (``"half"``, ``"full"``, ``"handling"``)."""
    try:
        return importlib.import_module(MODEL_MODULES[name])
    except KeyError:
        raise ValueError(f"model must be one of {', '.join(MODEL_MODULES)}, got {name!r}") from None


def model_of(vehicle):
    """The model module that runs ``vehicle`` (by its ``model``)."""
    name = getattr(vehicle, "model", None)
    if name is None:
        raise TypeError(f"vehicle must be a Vehicle or FullVehicle (see load_vehicle), "
                        f"got {type(vehicle).__name__}")
    return module(name)


def model_for(vehicle, input=None, steering=None):
    """The model module that runs ``vehicle`` under ``input``: a steering input (or a steering
    object ``steering``) runs the handling model of a full vehicle; on a half-car it is an
    error; every other input runs the vehicle's own model (:func:`model_of`)."""
    if input in STEERING_INPUTS or steering is not None:
        what = f"input={input!r}" if input is not None else "steering="
        if getattr(vehicle, "model", None) != "full":
            raise ValueError(f"{what} steers the vehicle: it needs a full vehicle (model = "
                             "\"full\"); the half-car has no yaw or tire slip")
        from ..vehicle import require_handling_data

        require_handling_data(vehicle, what)
        return module("handling")
    return model_of(vehicle)


def run_kinds(model):
    """``{kind: description}`` of the measured runs of a ``model`` vehicle: its module's
    ``RUN_KINDS``, then those of the models that run it (:data:`RUN_MODELS`)."""
    kinds = dict(module(model).RUN_KINDS)
    for other in RUN_MODELS.get(model, ()):
        kinds.update(module(other).RUN_KINDS)
    return kinds


def run_model(model, kind=None):
    """The model name whose module drives a measured run of kind ``kind`` of a ``model``
    vehicle: a model of :data:`RUN_MODELS` that declares the kind, else ``model`` itself
    (also for None or an unknown kind, which the run's checks refuse by name)."""
    if kind is not None and kind not in module(model).RUN_KINDS:
        for other in RUN_MODELS.get(model, ()):
            if kind in module(other).RUN_KINDS:
                return other
    return model
