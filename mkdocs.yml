site_name: mrmgen
site_description: Modular robot manipulator model and adaptive fuzzy impedance controller generator
docs_dir: docs
# outside the repository's tracked files (.gitignore); `mkdocs build --strict` fails on any warning
site_dir: site
strict: true
# the math renderer is part of the site (docs/hooks/katex.py copies KaTeX, pinned in package.json,
# into assets/katex/): pages render their formulas offline, no script or style from elsewhere
hooks:
  - docs/hooks/katex.py
exclude_docs: |
  /hooks/
theme:
  name: material
  font: false  # the system's fonts: Material's default loads its fonts from a font CDN
  features:
    - navigation.sections
    - navigation.indexes
    - content.code.copy
markdown_extensions:
  - tables
  - attr_list  # the model page's section anchors, #section-N
  - toc:
      permalink: true
  - admonition
  - pymdownx.superfences
  - pymdownx.arithmatex:
      generic: true
extra_javascript:
  - assets/katex/katex.min.js
  - javascripts/katex-render.js
extra_css:
  - assets/katex/katex.min.css
  - stylesheets/extra.css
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
