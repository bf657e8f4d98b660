"""Chain -> SymbolicModel (SymPy) -> ModelFunctions (CasADi). Knows nothing of files or C."""
from .symbolic import Program, SymbolicModel, derive_model
from .to_casadi import FUNCTIONS, ModelFunctions, arithmetic_operations, model_functions

__all__ = ["Program", "SymbolicModel", "derive_model", "FUNCTIONS", "ModelFunctions",
           "model_functions", "arithmetic_operations"]
