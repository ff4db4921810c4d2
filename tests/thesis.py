"""The thesis models as the engine reads them, shared by the tests (one derivation
per test session; each is cached on its model object)."""
from pathlib import Path

from derive import indices, loader
from models.printed import full_car as printed_full_car
from models.printed import quarter_car as printed

ROOT = Path(__file__).resolve().parent.parent
MODELS = ROOT / "models"

#: The thesis quarter car (models/quarter_car.py), the one the printed forms use.
QUARTER_CAR = printed.MODEL
#: The thesis full car (models/full_car.py).
FULL_CAR = printed_full_car.MODEL

_loaded = {}


def derivation(model=QUARTER_CAR):
    """The engine's derivation of a model (cached)."""
    return indices.derive(model)


def model(name: str):
    """A shipped model by name, loaded once."""
    if name == "quarter_car":
        return QUARTER_CAR
    if name == "full_car":
        return FULL_CAR
    if name not in _loaded:
        _loaded[name] = loader.load(MODELS / f"{name}.py")
    return _loaded[name]
