# The same checks as CI, with the same tools: each hook runs .ci/check, which uses the
# `lint` extra's pinned ruff, clang-format and mypy from .venv (`pip install -e '.[test,lint]'`), so
# the versions are set in one place (pyproject.toml) and a commit sees what CI sees.
#   pre-commit install            once: the checks then run before every commit
#   pre-commit run --all-files    all of them on the whole tree (the same as `.ci/check`)
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff check and ruff format --check
        entry: .ci/check lint
        language: system
        pass_filenames: false
        types_or: [python, pyi, jupyter, toml]
      - id: clang-format
        name: clang-format --dry-run --Werror (the core's C++)
        entry: .ci/check format
        language: system
        pass_filenames: false
        types_or: [c++]
      - id: mypy
        name: mypy (the package and the core's stubs)
        entry: .ci/check types
        language: system
        pass_filenames: false
        types_or: [python, pyi, toml]
