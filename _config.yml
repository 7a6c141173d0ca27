# Jupyter Book 1.x configuration of stsbook.
# `make book` fetches MathJax 3 from the npm registry into _build/assets/static (never
# committed), and this file points the build at that local copy, so the built HTML makes
# no request off the machine.
title: "stsbook: tethered subsatellite roll stability"
author: stsbook contributors
copyright: "2024"  # the first year; book/_ext/reader_pages.py extends it to the build year
only_build_toc_files: true
exclude_patterns: [_build, .venv, .git, .pytest_cache, .ci, node_modules, "**.ipynb_checkpoints", README.md, benchmarks, tests, src, figures-out]

# Chapters are executed once and their outputs cached (jupyter-cache) under a key of the package
# sources (book/_ext/execution_cache.py): a rebuild re-executes only what changed.
execute:
  execute_notebooks: cache
  timeout: 300
  allow_errors: false
  stderr_output: error

parse:
  myst_enable_extensions:
    - colon_fence
    - dollarmath
    - amsmath
    - substitution
  myst_dmath_double_inline: true

bibtex_bibfiles:
  - book/references.bib
bibtex_reference_style: author_year

html:
  favicon: book/_static/favicon.svg
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: true
  home_page_in_navbar: true

launch_buttons:
  thebe: false
  binderhub_url: ""
  colab_url: ""

repository:
  url: ""

sphinx:
  local_extensions:
    paper_equations: book/_ext
    paper_figures: book/_ext
    reader_pages: book/_ext
    phone_figures: book/_ext
    execution_cache: book/_ext
  config:
    # Equations carry the paper's numbers (book/_ext/paper_equations.py).
    math_numfig: false
    math_eqref_format: "Eq. ({number})"
    numfig: true
    # Offline assets, copied in by `make book` (book/_ext/fetch_assets.sh).
    html_static_path: ["book/_static", "_build/assets/static"]
    html_css_files: ["stsbook.css"]
    html_context:
      default_mode: light
    # MathJax's startup component loads only TeX input, CHTML output and assistive MathML
    # (screen readers); no contextual menu (0.4 MB that no reader needs to read the math).
    mathjax_path: vendor/mathjax/startup.js
    mathjax3_config:
      loader:
        load: ["input/tex", "output/chtml", "a11y/assistive-mml"]
    # Pages that embed widgets load book/_static/stsbook-frames.js, which draws the
    # kernel-free explorers (slider + pre-rendered frames) without the ipywidgets manager.
    nb_ipywidgets_js:
      stsbook-frames.js: {}
    nb_render_markdown_format: myst
    nb_execution_show_tb: true
    nb_merge_streams: true
    bibtex_default_style: plain
