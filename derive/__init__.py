"""Chain -> SymbolicModel (SymPy) -> ModelFunctions (CasADi). Knows nothing of files or C."""

from mrmgen.derivation.symbolic import Program, SymbolicModel, derive_model
from mrmgen.derivation.to_casadi import FUNCTIONS, ModelFunctions, arithmetic_operations, model_functions

__all__ = [
    "Program",
    "SymbolicModel",
    "derive_model",
    "FUNCTIONS",
    "ModelFunctions",
    "model_functions",
    "arithmetic_operations",
]
