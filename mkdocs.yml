# The documentation site: `mkdocs build --strict` (run by tests/test_docs_site.py, warnings are errors).
site_name: rocket-sym
site_description: NOL Ballistics Research Report 103 (1965) as checked, executable mathematics
docs_dir: docs
strict: true
use_directory_urls: false
theme:
  name: mkdocs
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Installing: install.md
  - Reading the derivation report: derivation.md
  - Numerics: numerics.md
  - Performance: performance.md
  - Physical data: physical.md
  - The rocket file: rocket-file.md
  - The rolling rocket: rolling.md
  - The fuller model: full_model.md
  - Monte Carlo: montecarlo.md
  - Trusting nothing: safety.md
  - Figures and fits: figures.md
  - Code generation: codegen.md
  - Architecture: architecture.md
  - Contracts: contracts.md
  - API reference:
      - Top level: api/index.md
      - Trajectories: api/trajectories.md
      - Rockets and assessment: api/rockets.md
      - Derivation: api/derivation.md
      - The report's cases: api/report.md
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - fenced_code
  - admonition
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            show_signature_annotations: false
            members_order: source
            filters: ["!^_"]
            heading_level: 2
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
