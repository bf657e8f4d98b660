site_name: mrmgen
site_description: Modular robot manipulator model and adaptive fuzzy impedance controller generator
docs_dir: docs
# outside the repository's tracked files (.gitignore); `mkdocs build --strict` fails on any warning
site_dir: site
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - navigation.indexes
    - content.code.copy
extra_css:
  - stylesheets/extra.css
markdown_extensions:
  - tables
  - toc:
      permalink: true
  - admonition
  - pymdownx.superfences
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

nav:
  - Home: index.md
  - Tutorials:
      - The paper's example: tutorial/paper-example.md
      - An arm from a URDF: tutorial/urdf-arm.md
      - A robot from modules: tutorial/modules-robot.md
  - How-to guides:
      - Targets and the controller in the loop: targets.md
      - Tuning the gains: tuning.md
      - MuJoCo as the plant: mujoco.md
      - A campaign on a cluster: how-to/campaign-on-a-cluster.md
      - Identifying the friction: how-to/identify-friction.md
  - Reference:
      - Configuration file: reference/configuration.md
      - Configuration keys: reference/configuration-keys.md
      - Command line: reference/cli.md
      - Exit codes: reference/exit-codes.md
      - Verdicts and metrics: verdicts.md
      - Python API: reference/python-api.md
      - Generated folder: reference/generated-folder.md
      - Controller C API: reference/c-api.md
      - Output folders: output.md
      - Limits: limits.md
      - MISRA C deviations: misra.md
  - Explanation:
      - The model and its equations: explanation/model.md
      - What each part of the controller does: explanation/ablation.md
      - The design stage: design.md
      - Validation: validation.md
      - What the tests check: explanation/tests.md
      - Safety on the physical robot: safety.md
      - Modules: modules.md
      - Firmware per module, over a bus: bus.md
      - Campaigns: campaigns.md
      - Benchmarks: explanation/benchmarks.md
      - Layout: explanation/layout.md
