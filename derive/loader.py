"""Load a model description: one Python file of data that defines ``model``.

Shipped models live in the top-level ``models/`` folder; ``python -m derive
path/to/my_model.py`` loads a user's file the same way.  A file is loaded by path
(not imported as a package), so it may live anywhere.
"""
from __future__ import annotations

import hashlib
import importlib.util
import sys
from pathlib import Path

from . import vocabulary as V

ROOT = Path(__file__).resolve().parent.parent
MODELS = ROOT / "models"


def shipped() -> list[Path]:
    """The model files of ``models/``, in name order (files starting with ``_`` are
    helpers, not models)."""
    return sorted(p for p in MODELS.glob("*.py") if not p.name.startswith("_"))


def load(path: str | Path) -> V.Model:
    """The ``model`` a file defines; :class:`derive.vocabulary.ModelError` if it
    defines none or the description does not check."""
    path = Path(path).resolve()
    if not path.is_file():
        raise V.ModelError(f"no model file {path}")
    name = f"_model_{path.stem}_{hashlib.sha256(str(path).encode()).hexdigest()[:8]}"
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except V.ModelError as exc:
        raise V.ModelError(f"{path}: {exc}") from None
    finally:
        sys.modules.pop(name, None)
    model = getattr(module, "model", None)
    if not isinstance(model, V.Model):
        raise V.ModelError(f"{path}: defines no `model = Model(...)`")
    model.file = str(path)
    return model
