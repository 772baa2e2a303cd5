"""reference and compare are pure NumPy: importing them must not pull in moderngl."""
from __future__ import annotations

import subprocess
import sys


def test_reference_and_compare_never_import_moderngl():
    code = ("import sys; import shaderlab.reference, shaderlab.reference.raster, shaderlab.compare.tolerance; "
            "import shaderlab.reference.models as m; m.MODELS['gouraud']; "
            "print('moderngl' in sys.modules, 'glcontext' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False False"


def test_the_registry_holds_every_model_under_its_own_name():
    import importlib

    from shaderlab.reference.contract import ReferenceModel
    from shaderlab.reference.models import MODELS

    defined = {}
    for module in ("seed_models", "classic_models", "textured", "world_models"):
        found = vars(importlib.import_module(f"shaderlab.reference.{module}"))
        defined.update({model.name: model for model in found.values() if isinstance(model, ReferenceModel)})
    assert {name: MODELS[name] for name in MODELS} == defined
    assert all(MODELS[name].name == name for name in MODELS)
    assert "phongg" not in MODELS and len(MODELS) == len(defined)


def test_a_check_of_one_model_imports_only_its_module():
    code = ("import sys; import shaderlab.spec, shaderlab.compare.expect, shaderlab.compare.verdict; "
            "from shaderlab.reference import MODELS; MODELS['passthrough']; "
            "print(sorted(m.rpartition('.')[2] for m in sys.modules if m.startswith('shaderlab.reference.')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "['_common', 'contract', 'lighting', 'models', 'seed_models']"
