"""What the design stage and the validation both compute from a chain's description: its rigid-body
dynamics (Pinocchio, `pinocchio_model`) and the controller's fuzzy basis (`fuzzy`). Below the
design (mrmgen.design) and above the description (mrmgen.config); imports nothing of runtime/."""
