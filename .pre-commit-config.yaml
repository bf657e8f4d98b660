# pre-commit hooks (`pre-commit install`): the same checks as .ci/run, run with the tools the
# test extra installs (pip install -e ".[test]"), so nothing is downloaded.
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff check
        entry: ruff check --force-exclude
        language: system
        types: [python]
      - id: ruff-format
        name: ruff format
        entry: ruff format --force-exclude
        language: system
        types: [python]
      - id: mypy
        name: mypy
        entry: mypy
        language: system
        pass_filenames: false  # the package as a whole, as configured in pyproject.toml
        types: [python]
